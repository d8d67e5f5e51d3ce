#include "swarmsim/world/world.h"

#include "swarmsim/world/geojson.h"

namespace swarmsim::world {

World LoadWorld(const WorldParams& params, const OriginParams& origin) {
  World w;
  if (!params.dem.empty()) w.dem = LoadDem(params.dem, origin.point());
  if (!params.buildings.empty()) {
    GeoJsonOptions options;
    if (params.buildings_wgs84) options.frame = geodesy::LocalFrame(origin.point());
    options.level_height_m = params.level_height_m;
    options.default_height_m = params.default_building_height_m;
    w.buildings = LoadGeoJsonBuildings(params.buildings, options, &w.heights);
  }
  w.pads = params.pads;
  return w;
}

}  // namespace swarmsim::world
