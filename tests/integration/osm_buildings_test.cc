// OpenStreetMap buildings as they usually are, without heights: converted by
// swarmsim-osm-to-geojson, validated and run at world.default_building_height_m, and
// refused by validate exactly where run would fail.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

namespace fs = std::filesystem;

TEST(OsmBuildings, WithoutHeightsTheyValidateAndRunAtTheDefaultHeight) {
  const std::string tool = std::string(SWARMSIM_BIN_DIR) + "/swarmsim-osm-to-geojson";
  if (!fs::exists(tool)) GTEST_SKIP() << "built without libosmium";
  const std::string dir = FreshDir("osm_town");
  const CommandResult converted =
      Shell(tool + " " SWARMSIM_SOURCE_DIR "/world/test/data/town_noheight.osm " + dir +
            "/osm_town.geojson");
  ASSERT_EQ(converted.exit_code, 0) << converted.output;
  const std::string scenario = dir + "/osm_town.yaml";
  fs::copy_file(TestScenario("osm_town.yaml"), scenario);
  const std::string geojson = fs::canonical(dir + "/osm_town.geojson").string();

  const CommandResult valid = Swarmsim("validate " + scenario);
  EXPECT_EQ(valid.exit_code, 0) << valid.output;
  EXPECT_NE(valid.output.find(scenario + ":11: world.default_building_height_m: warning: 1 of 2 "
                              "buildings in " + geojson +
                              " have no height or building:levels; they stand 8 m tall"),
            std::string::npos)
      << valid.output;
  // Without the default, validate refuses what engine and netsim would.
  const CommandResult no_default =
      Swarmsim("validate " + scenario + " --set world.default_building_height_m=-1");
  EXPECT_NE(no_default.exit_code, 0);
  EXPECT_NE(no_default.output.find(": world.buildings: " + geojson +
                                   ": features[0]: no height or building:levels and no default "
                                   "height"),
            std::string::npos)
      << no_default.output;
  // A UAV standing inside the house (17-26 m east, 0-11 m north of the origin), whatever its z.
  const CommandResult inside = Swarmsim("validate " + scenario +
                                        " --set uavs.count=1 --set 'uavs.center_m=[21, 5, 0]'");
  EXPECT_NE(inside.exit_code, 0);
  EXPECT_NE(inside.output.find(": uavs.positions_m: UAV 0 starts inside building 0 of " +
                               geojson),
            std::string::npos)
      << inside.output;

  const std::string out = dir + "/out";
  const CommandResult run = Swarmsim("run " + scenario + " --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("swarmsim: world: 1 of 2 buildings without height or building:levels "
                            "stood 8 m tall (world.default_building_height_m)"),
            std::string::npos)
      << run.output;
  const nlohmann::json j = nlohmann::json::parse(ReadFile(out + "/run.json"));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["world"].dump(),
            R"({"buildings":2,"default_building_height_m":8.0,"default_height_buildings":1})");
}

}  // namespace
}  // namespace swarmsim::testing
