// Runs swarmsim-osm-to-geojson on a hand-written extract and loads the result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "swarmsim/netsim/geojson.h"

namespace swarmsim::netsim {
namespace {

TEST(OsmToGeoJson, BuildingsWithHeightsAndLevels) {
  const std::string out = ::testing::TempDir() + "town.geojson";
  const std::string cmd =
      std::string(SWARMSIM_OSM_TOOL) + " netsim/test/data/town.osm " + out + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  GeoJsonOptions o;
  o.wgs84 = true;
  o.origin_lat_deg = 39.5;
  o.origin_lon_deg = -0.4;
  const auto b = LoadGeoJsonBuildings(out, o);
  ASSERT_EQ(b.size(), 2u);  // the highway is not a building
  EXPECT_DOUBLE_EQ(b[0].height_m + b[1].height_m, 12.5 + 15.0);
  // First building: 0.0002 deg square, about 17.2 m x 22.3 m, at the origin.
  const Building& small = b[0].height_m == 12.5 ? b[0] : b[1];
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const Vec2& v : small.footprint) {
    min_x = std::min(min_x, v.x);
    max_x = std::max(max_x, v.x);
    min_y = std::min(min_y, v.y);
    max_y = std::max(max_y, v.y);
  }
  EXPECT_NEAR(min_x, 0.0, 0.01);
  EXPECT_NEAR(min_y, 0.0, 0.01);
  EXPECT_NEAR(max_x, 0.0002 * M_PI / 180 * 6378137.0 * std::cos(39.5 * M_PI / 180), 0.05);
  EXPECT_NEAR(max_y, 0.0002 * M_PI / 180 * 6378137.0, 0.05);
}

}  // namespace
}  // namespace swarmsim::netsim
