// Vision landing (thesis ch. 8) through real processes: swarmsim-engine renders
// the camera frames of the UAV whose landing module switched its camera on,
// swarmsim-landing detects the pad in them and steers; the engine measures the
// landing error on the truth. A few seeds of the results' assertions
// (docs/results-landing.md has the 30-seed runs): GPS-only lands 0.5-1.5 m off
// on average, Algorithm 8.2 within 0.11 m on average and always on the pad,
// Algorithm 8.1 takes longer than 8.2.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

struct Landing {
  std::string dir;            // the run's output folder
  double error_m = -1;              // engine: truth horizontal distance to the landing point
  bool on_pad = false;              // engine: rests on the pad's board
  double landing_time_s = -1;       // landing module
  bool aborted = true;              // landing module
  int longest_gap_frames = -1;      // landing module
  std::int64_t camera_frames = -1;  // engine: frames rendered
  int vision_frames = -1;           // landing module: frames processed
};

// Runs landing_short.yaml with `strategy` and `seed` in build/test-runs/landing_<strategy>_<seed><tag>.
Landing RunLanding(const std::string& strategy, int seed, const std::string& tag = "") {
  const std::string out = FreshDir("landing_" + strategy + "_" + std::to_string(seed) + tag);
  std::string yaml = ReadFile(TestScenario("landing_short.yaml"));
  yaml = std::regex_replace(yaml, std::regex("strategy: adaptive"), "strategy: " + strategy);
  const std::string scenario = out + "/scenario.yaml";
  std::ofstream(scenario) << yaml;
  const CommandResult r = Swarmsim("run " + scenario + " --quiet --seed " + std::to_string(seed) +
                                   " --out " + out + "/run");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = nlohmann::json::parse(ReadFile(out + "/run/run.json"))["metrics"];
  Landing l;
  l.dir = out + "/run";
  const nlohmann::json& agent = m["landing"]["agents"][0];
  EXPECT_TRUE(agent["landed"].get<bool>()) << strategy << " seed " << seed;
  if (!agent["landed"].get<bool>()) return l;
  l.error_m = m["engine"]["landing"]["error_m"][0].get<double>();
  l.on_pad = m["engine"]["landing"]["on_pad"][0].get<bool>();
  l.landing_time_s = agent["landing_time_s"].get<double>();
  l.aborted = agent["aborted"].get<bool>();
  l.longest_gap_frames = agent["longest_gap_frames"].get<int>();
  l.camera_frames = m["engine"].value("camera_frames", std::int64_t{0});
  l.vision_frames = agent["frames"].get<int>();
  std::printf(
      "%s seed %d: error %.3f m, on pad %d, landing time %.1f s, aborted %d, longest gap %d "
      "frames, "
      "%lld camera frames\n",
      strategy.c_str(), seed, l.error_m, l.on_pad, l.landing_time_s, l.aborted,
      l.longest_gap_frames, static_cast<long long>(l.camera_frames));
  return l;
}

// The GNSS error (0.68 m per axis) puts the GPS-only landings where the
// thesis's were (0.51-1.44 m, mean 0.85 m); no camera frame is rendered.
TEST(LandingCosim, GpsOnlyLandsWhereTheThesisGpsLandingsDid) {
  double sum = 0;
  const int seeds = 4;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Landing l = RunLanding("gps", seed);
    EXPECT_EQ(l.camera_frames, 0);
    sum += l.error_m;
  }
  EXPECT_GE(sum / seeds, 0.5);
  EXPECT_LE(sum / seeds, 1.5);
}

// Algorithm 8.2 lands on the pad, within the thesis's 0.11 m on average, and
// Algorithm 8.1 takes longer from the same height (Table 8.3). The camera
// renders only while the landing module is in its vision stage: one frame per
// frame the agent processed.
TEST(LandingCosim, AdaptiveLandsOnThePadWithinElevenCentimetresAndStaticIsSlower) {
  double sum = 0;
  double adaptive_time = 0;
  std::string first_dir;
  for (int seed : {1, 2}) {
    const Landing l = RunLanding("adaptive", seed);
    EXPECT_TRUE(l.on_pad) << "seed " << seed;
    EXPECT_FALSE(l.aborted);
    EXPECT_EQ(l.camera_frames, l.vision_frames);
    EXPECT_GT(l.vision_frames, 100);
    sum += l.error_m;
    if (seed == 1) adaptive_time = l.landing_time_s, first_dir = l.dir;
  }
  EXPECT_LE(sum / 2, 0.11);
  // Determinism: the same seed again gives the same frames, commands and flight, byte for byte.
  const std::string again = RunLanding("adaptive", 1, "_again").dir;
  for (const char* file : {"/trajectories.csv", "/events.jsonl"}) {
    const std::string a = ReadFile(first_dir + file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == ReadFile(again + file)) << file << " differs on repeat";
  }
  const Landing fixed = RunLanding("static", 1);
  EXPECT_GT(fixed.landing_time_s, adaptive_time);
}

// A vision strategy without a camera is refused by the scenario check, with the reason.
TEST(LandingCosim, VisionWithoutACameraFailsWithTheReason) {
  const std::string out = FreshDir("landing_no_camera");
  std::string yaml = ReadFile(TestScenario("landing_short.yaml"));
  yaml = std::regex_replace(yaml, std::regex("camera: \\{enabled: true, rate_hz: 5\\}"), "camera: {enabled: false}");
  std::ofstream(out + "/scenario.yaml") << yaml;
  const CommandResult r = Swarmsim("run " + out + "/scenario.yaml --quiet --out " + out + "/run");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("modules[0].params.strategy: adaptive needs engine.camera.enabled: true"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace swarmsim::testing
