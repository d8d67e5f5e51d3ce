// Runs swarmsim-osm-to-geojson on a hand-written extract and loads the result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "swarmsim/world/geojson.h"

namespace swarmsim::world {
namespace {

TEST(OsmToGeoJson, BuildingsWithHeightsAndLevels) {
  const std::string out = ::testing::TempDir() + "town.geojson";
  const std::string cmd =
      std::string(SWARMSIM_OSM_TOOL) + " world/test/data/town.osm " + out + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  GeoJsonOptions o;
  o.frame = geodesy::LocalFrame({39.5, -0.4, 0.0});
  const auto b = LoadGeoJsonBuildings(out, o);
  ASSERT_EQ(b.size(), 2u);  // the highway is not a building
  EXPECT_DOUBLE_EQ(b[0].height_m + b[1].height_m, 12.5 + 15.0);
  // First building: a 0.0002 deg square at the origin, 17.203 m x 22.205 m on WGS84 at
  // 39.5 deg (see geojson_test.cc for the radii of curvature).
  const Building& small = b[0].height_m == 12.5 ? b[0] : b[1];
  Vec2 lo = small.footprint_m[0], hi = small.footprint_m[0];
  for (const Vec2& v : small.footprint_m) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_NEAR(lo.x(), 0.0, 0.01);
  EXPECT_NEAR(lo.y(), 0.0, 0.01);
  EXPECT_NEAR(hi.x(), 2 * 8.6013, 0.01);
  EXPECT_NEAR(hi.y(), 2 * 11.1025, 0.01);
}

}  // namespace
}  // namespace swarmsim::world
