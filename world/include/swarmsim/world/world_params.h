// The scenario's description of the world (`origin:` and `world:`), declared once:
// the schema, the defaults and docs/scenario.md derive from these tables.
#pragma once

#include <string>
#include <vector>

#include "swarmsim/core/geodesy.h"
#include "swarmsim/core/params.h"

namespace swarmsim::world {

/// Which markers a landing pad carries.
enum class PadLayout {
  kTwoMarker,    ///< the thesis's big + small marker
  kThreeMarker,  ///< plus a tiny marker at the landing point, seen down to 0.3 m
};

/// Names of PadLayout: "two_marker", "three_marker".
const EnumTable<PadLayout>& PadLayoutNames();

/// One landing pad lying on the world (`world.pads[k]` is pad k).
struct PadParams {
  double x_m = 0;                            ///< landing point, east [m] (required)
  double y_m = 0;                            ///< landing point, north [m] (required)
  double z_m = 0;                            ///< height of the pad surface [m]
  double heading_deg = 0;                    ///< rotation of the pad, CCW from east [deg]
  PadLayout layout = PadLayout::kTwoMarker;  ///< markers on the pad
  double big_size_m = 0.56;                  ///< big marker's border edge [m]
  double small_size_m = 0.18;                ///< small marker's border edge [m]
  double tiny_size_m = 0.06;                 ///< three_marker: tiny marker's border edge [m]
  double gap_m = 0.04;                       ///< white between neighbouring outer rings [m]
};

/// The static world of a scenario (`world:`).
struct WorldParams {
  std::string dem;               ///< terrain file (ESRI ASCII or GDAL raster, dem.h); "" = flat z 0
  std::string buildings;         ///< building footprints, GeoJSON; "" = none
  bool buildings_wgs84 = false;  ///< building coordinates are [lon, lat] around the origin
  double level_height_m = 3.0;   ///< height of one `building:levels` level [m]
  double default_building_height_m = -1;  ///< height of a building without height or
                                          ///< building:levels [m]; < 0: such a building is
                                          ///< an error
  std::vector<PadParams> pads;            ///< landing pads, pad k = entry k
};

/// The declaration of `world:`.
const params::Table<WorldParams>& WorldTable();

/// The WGS84 origin of the local ENU frame (`origin:`); by default the thesis's
/// test field near Valencia.
struct OriginParams {
  double lat_deg = 39.4823;  ///< latitude [deg]
  double lon_deg = -0.3464;  ///< longitude [deg]
  double alt_m = 0.0;        ///< height above the ellipsoid [m]

  /// As a geodetic point.
  geodesy::GeoPoint point() const { return {lat_deg, lon_deg, alt_m}; }
};

/// The declaration of `origin:`.
const params::Table<OriginParams>& OriginTable();

}  // namespace swarmsim::world
