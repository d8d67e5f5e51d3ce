// Runs swarmsim-osm-to-geojson on a hand-written extract and loads the result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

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

struct Converted {
  int exit_code = -1;
  std::string out, err;  // stdout, stderr
};

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs the tool with `args`; its stdout and stderr go to files named after the running
// test, since ctest runs the tests of this file side by side in one temporary folder.
Converted Convert(const std::string& args) {
  const std::string base = ::testing::TempDir() + "osm_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string cmd = std::string(SWARMSIM_OSM_TOOL) + " " + args + " > " + base +
                          ".out 2> " + base + ".err";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, Slurp(base + ".out"),
          Slurp(base + ".err")};
}

TEST(OsmToGeoJson, BuildingsWithoutHeightAndWhatWasLeftOut) {
  const std::string out = ::testing::TempDir() + "noheight.geojson";
  const Converted c = Convert("world/test/data/town_noheight.osm " + out);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.out,
            "2 buildings written to " + out +
                "\n1 of them have neither height nor building:levels: give --default-height or "
                "world.default_building_height_m\n");
  const std::string tool = "swarmsim-osm-to-geojson: ";
  EXPECT_EQ(c.err, tool + "warning: node 12: lat '1e999' lon '-0.3990' is not a "
                          "latitude/longitude; the node is dropped\n" +
                       tool + "left out 1 ways using a node whose coordinates are not a "
                              "latitude/longitude\n" +
                       tool + "left out 1 ways with nodes missing from the extract (cut by its "
                              "edge)\n" +
                       tool + "left out 1 ways that are not closed\n" + tool +
                       "left out 1 ways with fewer than 3 distinct nodes\n" + tool +
                       "left out 1 multipolygon relations that cannot be assembled (members "
                       "missing or rings not closed)\n");
  GeoJsonOptions o;
  o.frame = geodesy::LocalFrame({39.5, -0.4, 0.0});
  EXPECT_THROW(LoadGeoJsonBuildings(out, o), std::invalid_argument);
  o.default_height_m = 8;
  BuildingHeightCounts counts;
  const auto b = LoadGeoJsonBuildings(out, o, &counts);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(counts.from_default, 1);
  EXPECT_EQ(counts.from_levels, 1);
  // The converter can write the heights itself.
  const Converted h =
      Convert("world/test/data/town_noheight.osm " + out + " --default-height 7 --levels-height 2.5");
  ASSERT_EQ(h.exit_code, 0) << h.err;
  EXPECT_NE(h.out.find("1 of them have neither height nor building:levels: written 7 m tall "
                       "(--default-height)"),
            std::string::npos)
      << h.out;
  const auto given = LoadGeoJsonBuildings(out, GeoJsonOptions{.frame = o.frame}, &counts);
  EXPECT_EQ(counts.given, 2);
  EXPECT_DOUBLE_EQ(given[0].height_m + given[1].height_m, 7.0 + 2 * 2.5);
}

// Malformed XML is refused as FILE:LINE: (xml): problem, or FILE: (xml): problem where
// libosmium knows no line.
TEST(OsmToGeoJson, MalformedXmlNamesTheFileAndTheLine) {
  const std::string dir = ::testing::TempDir();
  const std::string bad = dir + "bad_syntax.osm", nested = dir + "bad_nested.osm";
  std::ofstream(bad) << "<osm version=\"0.6\">\n<node id=\"1\" <\n</osm>\n";
  std::ofstream(nested) << "<osm version=\"0.6\">\n<way id=\"1\"><nd ref=\"1\"><tag/></nd></way>\n"
                           "</osm>\n";
  const Converted syntax = Convert(bad + " " + dir + "bad.geojson");
  EXPECT_EQ(syntax.exit_code, 1);
  EXPECT_EQ(syntax.err, "swarmsim-osm-to-geojson: " + bad +
                            ":2: (xml): not well-formed (invalid token) (column 13)\n");
  const Converted element = Convert(nested + " " + dir + "bad.geojson");
  EXPECT_EQ(element.exit_code, 1);
  EXPECT_EQ(element.err,
            "swarmsim-osm-to-geojson: " + nested + ": (xml): No element inside <nd> allowed\n");
}

TEST(OsmToGeoJson, AFailedWriteIsAnError) {
  const Converted c = Convert("world/test/data/town.osm /dev/full");
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_EQ(c.out, "");
  EXPECT_EQ(c.err, "swarmsim-osm-to-geojson: cannot write /dev/full: No space left on device\n");
}

}  // namespace
}  // namespace swarmsim::world
