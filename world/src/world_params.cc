#include "swarmsim/world/world_params.h"

namespace swarmsim::world {

const EnumTable<PadLayout>& PadLayoutNames() {
  static const EnumTable<PadLayout> table{{PadLayout::kTwoMarker, "two_marker"},
                                          {PadLayout::kThreeMarker, "three_marker"}};
  return table;
}

namespace {

// A landing pad: AprilTag tag36h11 markers in a row, the smallest centred on the landing
// point; tag ids are given out in list order.
params::Table<PadParams> PadTable() {
  using P = PadParams;
  return params::Table<P>()
      .Number("x_m", &P::x_m, -1e7, 1e7, "landing point, east")
      .Required()
      .Number("y_m", &P::y_m, -1e7, 1e7, "landing point, north")
      .Required()
      .Number("z_m", &P::z_m, -1e4, 1e5, "height of the pad surface")
      .Number("heading_deg", &P::heading_deg, -360, 360, "rotation of the pad, CCW from east")
      .Choice("layout", &P::layout, PadLayoutNames(),
              "two_marker: the thesis's big + small marker; three_marker: plus a tiny marker at "
              "the landing point, seen down to 0.3 m (docs/landing.md)")
      .Number("big_size_m", &P::big_size_m, 0.01, 10, "big marker's border edge (thesis: 0.56)")
      .Number("small_size_m", &P::small_size_m, 0.01, 10,
              "small marker's border edge (thesis: 0.18)")
      .Number("tiny_size_m", &P::tiny_size_m, 0.01, 10, "three_marker: tiny marker's border edge")
      .Number("gap_m", &P::gap_m, 0, 10, "white between neighbouring markers' outer rings");
}

}  // namespace

const params::Table<WorldParams>& WorldTable() {
  using W = WorldParams;
  static const auto table =
      params::Table<W>()
          .File(
              "dem", &W::dem,
              "terrain: ESRI ASCII grid in local ENU metres, or a raster GDAL reads (GeoTIFF, ...) "
              "placed by its CRS around `origin` (docs/terrain.md; \"\" = flat ground at z 0)")
          .File("buildings", &W::buildings,
                "building footprints with heights, GeoJSON (engine collisions and netsim "
                "obstruction)")
          .Flag("buildings_wgs84", &W::buildings_wgs84,
                "building coordinates are [lon, lat] degrees around `origin`")
          .Number("level_height_m", &W::level_height_m, 0.5, 20,
                  "height of one `building:levels` level")
          .Number("default_building_height_m", &W::default_building_height_m, -1, 1000,
                  "height of a building that has neither `height` nor `building:levels` (most "
                  "OpenStreetMap buildings); -1: such a building is an error")
          .Sequence("pads", &W::pads, PadTable(),
                    "landing pads (pad k = the k-th entry), seen by engine.camera");
  return table;
}

const params::Table<OriginParams>& OriginTable() {
  using O = OriginParams;
  static const auto table =
      params::Table<O>()
          .Number("lat_deg", &O::lat_deg, -90, 90, "WGS84 latitude of the local ENU origin")
          .Number("lon_deg", &O::lon_deg, -180, 180, "WGS84 longitude of the origin")
          .Number("alt_m", &O::alt_m, -500, 9000, "height of the origin above the ellipsoid");
  return table;
}

}  // namespace swarmsim::world
