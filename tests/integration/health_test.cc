// A run whose UAVs collide must not look like a success: run.json's health, the
// summary line and `--fail-on` report it (docs/outputs.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

TEST(Health, CollidingUavsAreReportedAndFailOnExitsWithThree) {
  const std::string scenario = TestScenario("muscop_collide.yaml");
  const std::string out = FreshDir("health_collide");
  const CommandResult plain = Swarmsim("run " + scenario + " --out " + out);
  ASSERT_EQ(plain.exit_code, 0) << plain.output;  // without --fail-on the run succeeds
  const nlohmann::json run = nlohmann::json::parse(ReadFile(out + "/run.json"));
  EXPECT_EQ(run["status"], "completed");
  const nlohmann::json& health = run["health"];
  const nlohmann::json& engine = run["metrics"]["engine"];
  const int collisions = health["uav_collisions"].get<int>();
  EXPECT_GE(collisions, 1);
  EXPECT_EQ(health["uav_collisions"], engine["uav_collisions"]);
  // Each UAV-UAV contact is one collision event per UAV, one count per pair.
  int uav_events = 0;
  for (const nlohmann::json& e : Events(out, "collision")) uav_events += e["with"] == "uav";
  EXPECT_EQ(uav_events, 2 * collisions);
  EXPECT_EQ(health["near_misses"].get<std::size_t>(), Events(out, "near_miss").size());
  EXPECT_EQ(health["crashes"], 0);
  // The summary line says it, and the scenario's landing spacing was a warning.
  EXPECT_NE(plain.output.find("swarmsim: health: " + std::to_string(collisions) + " UAV collision"),
            std::string::npos)
      << plain.output;
  EXPECT_NE(plain.output.find("muscop_collide.yaml:18: modules[0].params.landing_spacing_m: "
                              "warning: slaves land landing_scale x their offset apart"),
            std::string::npos)
      << plain.output;

  const CommandResult failing =
      Swarmsim("run " + scenario + " --quiet --fail-on crash,collision --out " + FreshDir("health_fail_on"));
  EXPECT_EQ(failing.exit_code, 3) << failing.output;
  EXPECT_NE(failing.output.find("swarmsim: --fail-on collision: " + std::to_string(collisions) +
                                " UAV collision"),
            std::string::npos)
      << failing.output;
  EXPECT_EQ(failing.output.find("--fail-on crash"), std::string::npos) << failing.output;

  const CommandResult bad = Swarmsim("run " + scenario + " --fail-on collision,collisions");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.exit_code, 3);
  EXPECT_NE(bad.output.find(
                "--fail-on: 'collisions' is not one of: collision, crash, near_miss, failed, lost"),
            std::string::npos)
      << bad.output;
}

}  // namespace
}  // namespace swarmsim::testing
