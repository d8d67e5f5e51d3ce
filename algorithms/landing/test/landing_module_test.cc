// The landing module in the test bed (engine with its camera, channel and agents in one
// process, the real lockstep): the GPS baseline puts every UAV down near its own pad,
// Algorithm 8.2 on the camera lands on the pad within the thesis's accuracy, and the
// descriptor refuses scenarios the module cannot fly, word for word.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "swarmsim/agent/test_bed.h"
#include "swarmsim/landing/descriptor.h"
#include "swarmsim/landing/host.h"

namespace swarmsim::landing {
namespace {

const agent::TestBed& Bed() {
  static const agent::TestBed bed({{&Descriptor(), MakeHost}});
  return bed;
}

// A landing scenario that ends once every UAV is down: `seed`, `duration_s` [s], the uavs
// section `uavs` and the pads `pads` (flow style), the GNSS error and wind of
// scenarios/landing/ (0.68 m per axis, 3 m/s with gusts) and the engine keys `engine`
// (flow-style pairs; may be empty), the ideal radio, and the landing module with `params`
// (flow-style pairs).
std::string LandingScenario(int seed, int duration_s, std::string_view uavs,
                            std::string_view engine, std::string_view pads,
                            std::string_view params) {
  const std::string engine_keys = engine.empty() ? "" : std::string(engine) + ", ";
  return "seed: " + std::to_string(seed) + "\nduration_s: " + std::to_string(duration_s) +
         "\ncosim: {end_when_done: true}\nuavs: " + std::string(uavs) + "\nengine: {" +
         engine_keys +
         "sensors: {gnss_sigma_horizontal_m: 0.68, baro_sigma_m: 0.1}, wind: {speed_mps: 3.0, "
         "from_deg: 40}}\nworld: {pads: " +
         std::string(pads) +
         "}\nradio: {model: ideal}\nmodules:\n  - module: landing\n    params: {" +
         std::string(params) + "}\n";
}

// Two UAVs 3.6 m from two pads 20 m apart (UAV i on pad i), GPS landing from 12 m.
TEST(LandingModule, GpsLandsEveryUavNearItsOwnPadWithoutTheCamera) {
  const agent::TestBedRun run = Bed().Run(LandingScenario(
      /*seed=*/3, /*duration_s=*/120, "{count: 2, positions_m: [[-3, -2, 0], [17, -2, 0]]}", "",
      "[{x_m: 0, y_m: 0, layout: three_marker}, {x_m: 20, y_m: 0, layout: three_marker}]",
      "strategy: gps, altitude_m: 12"));
  EXPECT_TRUE(run.result.ended_early);  // both disarmed before 120 s
  const nlohmann::json& m = run.Metrics("landing");
  EXPECT_EQ(m["uavs_landed"], 2);
  EXPECT_EQ(m["aborts"], 0);
  const nlohmann::json& engine = run.Metrics("engine");
  EXPECT_EQ(engine.value("camera_frames", 0), 0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(m["agents"][i]["pad"], i);
    EXPECT_EQ(m["agents"][i]["frames"], 0);
    EXPECT_EQ(engine["landing"]["pad"][i], i) << "UAV " << i;
    // GNSS-sized: 0.68 m per axis, plus wind; far less than half the pads' spacing.
    EXPECT_LT(engine["landing"]["error_m"][i].get<double>(), 3.0) << "UAV " << i;
  }
  EXPECT_EQ(run.Events("landing_start").size(), 2u);
  EXPECT_EQ(run.Events("landing_complete").size(), 2u);
}

// Algorithm 8.2 lands on the pad within the thesis's 0.11 m (the thesis §8.2, Table 8.3),
// without abort, and the camera renders only the frames the agent processed. The scenario is
// tests/scenarios/landing_short.yaml: one UAV 3.6 m from a three-marker pad, approach at
// 12 m, camera at 5 Hz.
TEST(LandingModule, AdaptiveLandsOnThePadWithinElevenCentimetres) {
  const agent::TestBedRun run = Bed().Run(LandingScenario(
      /*seed=*/1, /*duration_s=*/200, "{count: 1, layout: grid, center_m: [-3, -2, 0]}",
      "camera: {enabled: true, rate_hz: 5}",
      "[{x_m: 0, y_m: 0, heading_deg: 17, layout: three_marker}]",
      "strategy: adaptive, altitude_m: 12"));
  const nlohmann::json& agent = run.Metrics("landing")["agents"][0];
  const nlohmann::json& engine = run.Metrics("engine");
  ASSERT_TRUE(agent["landed"].get<bool>());
  EXPECT_FALSE(agent["aborted"].get<bool>());
  EXPECT_TRUE(engine["landing"]["on_pad"][0].get<bool>());
  EXPECT_LE(engine["landing"]["error_m"][0].get<double>(), 0.11);
  EXPECT_GT(agent["frames"].get<int>(), 100);
  EXPECT_EQ(engine["camera_frames"].get<std::int64_t>(), agent["frames"].get<std::int64_t>());
  std::printf("adaptive seed 1: error %.3f m, landing time %.1f s, frames %d\n",
              engine["landing"]["error_m"][0].get<double>(), agent["landing_time_s"].get<double>(),
              agent["frames"].get<int>());
}

// The validation error of `yaml` (the test bed's file is test_bed.yaml).
std::string RefusalOf(const std::string& yaml) {
  try {
    Bed().Resolve(yaml);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "not refused";
}

TEST(LandingModule, RefusesAScenarioWithoutPads) {
  EXPECT_EQ(RefusalOf("uavs: {count: 1}\n"
                      "modules:\n"
                      "  - module: landing\n"
                      "    params: {strategy: gps}\n"),
            "test_bed.yaml:1: world.pads: is empty; the landing UAVs have nowhere to land");
}

TEST(LandingModule, RefusesPadsThatDoNotExist) {
  const std::string pads = "world:\n  pads: [{x_m: 0, y_m: 0}, {x_m: 5, y_m: 0}]\n";
  EXPECT_EQ(RefusalOf("uavs: {count: 1}\n" + pads +
                      "modules:\n"
                      "  - module: landing\n"
                      "    params: {strategy: gps, pad: 2}\n"),
            "test_bed.yaml:6: modules[0].params.pad: 2 but world.pads has 2 pads");
  EXPECT_EQ(RefusalOf("uavs: {count: 3}\n" + pads +
                      "modules:\n"
                      "  - module: landing\n"
                      "    params: {strategy: gps}\n"),
            "test_bed.yaml:6: modules[0].params.pad: -1 (UAV i on pad i): 3 UAVs land on pads "
            "0..2 but world.pads has 2 (add pads or set params.pad)");
}

TEST(LandingModule, RefusesAVisionStrategyWithoutTheCamera) {
  EXPECT_EQ(RefusalOf("uavs: {count: 1}\n"
                      "world:\n  pads: [{x_m: 0, y_m: 0}]\n"
                      "modules:\n"
                      "  - module: landing\n"
                      "    params: {strategy: static}\n"),
            "test_bed.yaml:6: modules[0].params.strategy: static needs engine.camera.enabled: "
            "true");
}

// Every problem at once, each on the line of its own key.
TEST(LandingModule, ReportsEveryProblemOnItsOwnLine) {
  EXPECT_EQ(RefusalOf("uavs: {count: 1}\n"
                      "world:\n  pads: []\n"
                      "modules:\n"
                      "  - module: landing\n"
                      "    params: {strategy: adaptive}\n"),
            "test_bed.yaml:3: world.pads: is empty; the landing UAVs have nowhere to land\n"
            "test_bed.yaml:6: modules[0].params.strategy: adaptive needs "
            "engine.camera.enabled: true");
}

}  // namespace
}  // namespace swarmsim::landing
