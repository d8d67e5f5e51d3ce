// A scenario's runs against its baseline: the one-line reports a user reads, and the
// multi-seed decision (tolerance, Welch's test, Bonferroni) on synthetic samples.
#include "swarmsim/cli/metric_comparison.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace swarmsim::cli {
namespace {

using scenario::MetricKind;

// One seed's baseline: a value and a tolerance per metric.
ScenarioBaseline OneSeed(const std::map<std::string, std::pair<double, Tolerance>>& metrics) {
  ScenarioBaseline b;
  for (const auto& [path, entry] : metrics) {
    b.metrics[path] = {{entry.first, 0, 1}, {entry.first}, entry.second};
  }
  return b;
}

// Runs (as many as the longest list) that report `metrics`.
ScenarioRuns Runs(const std::map<std::string, std::vector<double>>& metrics) {
  ScenarioRuns runs;
  for (const auto& [path, values] : metrics) {
    runs.metrics[path] = {{.kind = MetricKind::kValue}, values};
    runs.runs = std::max(runs.runs, static_cast<int>(values.size()));
  }
  return runs;
}

std::vector<std::string> Lines(const ScenarioVerdict& v) {
  std::vector<std::string> lines;
  for (const MetricVerdict& m : v.metrics) {
    if (!m.line.empty()) lines.push_back(m.line);
  }
  return lines;
}

TEST(MetricComparison, OneSeedReportsEachDriftOnOneLine) {
  const ScenarioBaseline b = OneSeed({{"takeoff.plan.takeoff_time_s", {31.4, {.abs = 0.01}}},
                                      {"engine.crashes", {0, {.abs = 0}}},
                                      {"netsim.delivery_ratio", {0.98, {.rel = 0.01}}}});
  const ScenarioVerdict v = CompareScenario("takeoff.yaml", b,
                                            Runs({{"takeoff.plan.takeoff_time_s", {34.55}},
                                                  {"engine.crashes", {0}},
                                                  {"netsim.delivery_ratio", {0.9703}}}));
  EXPECT_EQ(Lines(v), (std::vector<std::string>{"takeoff.yaml: takeoff.plan.takeoff_time_s: "
                                                "baseline 31.4, measured 34.55, tolerance 0.01"}));
  EXPECT_TRUE(v.Failed());
  EXPECT_EQ(v.With(Outcome::kPassed),
            (std::vector<std::string>{"engine.crashes", "netsim.delivery_ratio"}));
}

TEST(MetricComparison, AMissingMetricFailsAndANewOneIsOnlyNamed) {
  const ScenarioBaseline b = OneSeed({{"engine.min_separation_m", {3.5, {.rel = 0.001}}}});
  const ScenarioVerdict v = CompareScenario("s.yaml", b, Runs({{"muscop.uavs_landed", {4}}}));
  EXPECT_EQ(Lines(v), (std::vector<std::string>{"s.yaml: engine.min_separation_m: baseline 3.5, "
                                                "measured missing, tolerance 0.0035"}));
  EXPECT_EQ(v.With(Outcome::kNew), (std::vector<std::string>{"muscop.uavs_landed"}));
  EXPECT_TRUE(v.Failed());
  EXPECT_FALSE(CompareScenario("s.yaml", {}, Runs({{"muscop.uavs_landed", {4}}})).Failed());
}

ScenarioBaseline Seeds(const std::map<std::string, std::vector<double>>& samples,
                       Tolerance tolerance) {
  ScenarioBaseline b;
  b.seeds = static_cast<int>(samples.begin()->second.size());
  for (const auto& [path, values] : samples)
    b.metrics[path] = {Summarise(values), values, tolerance};
  return b;
}

TEST(MetricComparison, SeveralSeedsGiveMeanAndSdAndTheTest) {
  // t = -19.10 on 7.88 degrees of freedom: p = 6.99e-08 (numerical integration of the
  // Student's t density, independent of Boost).
  const ScenarioBaseline b = Seeds({{"t_s", {30.1, 30.5, 29.8, 30.3, 30.0}}}, {.abs = 0.01});
  const ScenarioVerdict v =
      CompareScenario("s.yaml", b, Runs({{"t_s", {33.2, 33.5, 32.9, 33.4, 33.1}}}));
  EXPECT_EQ(v.tested, 1);
  EXPECT_EQ(v.alpha, 0.01);
  EXPECT_EQ(Lines(v), (std::vector<std::string>{
                          "s.yaml: t_s: baseline 30.14 ± 0.270185, measured 33.22 ± 0.238747, "
                          "tolerance 0.01 (Welch p 7e-08 < 0.01)"}));
}

TEST(MetricComparison, AMoveWithinTheNoiseIsNoDrift) {
  const ScenarioBaseline b = Seeds({{"t_s", {30.1, 30.5, 29.8, 30.3, 30.0}}}, {.abs = 0.01});
  EXPECT_FALSE(
      CompareScenario("s.yaml", b, Runs({{"t_s", {30.4, 29.9, 30.2, 30.6, 30.1}}})).Failed());
}

TEST(MetricComparison, ASignificantMoveWithinTheToleranceIsNoDrift) {
  const ScenarioBaseline b = Seeds({{"t_s", {30.1, 30.5, 29.8, 30.3, 30.0}}}, {.abs = 5});
  EXPECT_FALSE(
      CompareScenario("s.yaml", b, Runs({{"t_s", {33.2, 33.5, 32.9, 33.4, 33.1}}})).Failed());
}

TEST(MetricComparison, AMetricConstantOverSeedsOnBothSidesIsComparedWithItsTolerance) {
  const ScenarioBaseline b = Seeds({{"uavs_landed", {4, 4, 4}}, {"t_s", {1, 2, 3}}}, {.abs = 0});
  const ScenarioVerdict v =
      CompareScenario("s.yaml", b, Runs({{"uavs_landed", {3, 3, 3}}, {"t_s", {1, 2, 3}}}));
  EXPECT_EQ(v.tested, 1);  // t_s only
  EXPECT_EQ(Lines(v), (std::vector<std::string>{
                          "s.yaml: uavs_landed: baseline 4 ± 0, measured 3 ± 0, tolerance 0"}));
}

TEST(MetricComparison, AMetricOnlySomeRunsReportIsComparedByHowManyDo) {
  // The master's own figures: whichever UAV became master reports them.
  ScenarioBaseline b = Seeds({{"takeoff.plan.steps", {2, 2, 2, 2, 2, 2, 2, 2}}}, {.abs = 0});
  b.metrics["takeoff.agents.3.plan.steps"] = {Summarise({2, 2}), {2, 2}, {.abs = 0}};
  b.metrics["takeoff.agents.1.plan.steps"] = {Summarise({1, 1, 1}), {1, 1, 1}, {.abs = 0}};
  ScenarioRuns runs = Runs(
      {{"takeoff.plan.steps", {2, 2, 2, 2, 2, 2, 2, 2}}, {"takeoff.agents.3.plan.steps", {1}}});
  const ScenarioVerdict v = CompareScenario("s.yaml", b, runs);
  EXPECT_FALSE(v.Failed()) << ::testing::PrintToString(Lines(v));
  EXPECT_EQ(v.tested, 2);  // the two presence tests
  EXPECT_EQ(v.With(Outcome::kPartial), (std::vector<std::string>{"takeoff.agents.1.plan.steps",
                                                                 "takeoff.agents.3.plan.steps"}));
  // Reported by all 8 recorded runs and by none now: p = 2 / C(16, 8) = 0.00016 < 0.01 / 2.
  runs.metrics.erase("takeoff.plan.steps");
  const ScenarioVerdict gone = CompareScenario("s.yaml", b, runs);
  EXPECT_EQ(gone.With(Outcome::kMissing), (std::vector<std::string>{"takeoff.plan.steps"}));
  EXPECT_EQ(Lines(gone), (std::vector<std::string>{
                             "s.yaml: takeoff.plan.steps: baseline in 8 of 8 runs, measured in 0 "
                             "of 8 runs (Fisher p 0.00016 < 0.0033)"}));
}

// The family-wise false-alarm rate over `metrics` independent normal metrics with
// `seeds` seeds a side, in `trials` synthetic checks of unchanged runs.
double FamilyFalseAlarms(int trials, int metrics, int seeds) {
  std::mt19937_64 random(2024);
  std::normal_distribution<double> noise(100, 1);
  int alarms = 0;
  for (int trial = 0; trial < trials; ++trial) {
    std::map<std::string, std::vector<double>> before, after;
    for (int m = 0; m < metrics; ++m) {
      for (int s = 0; s < seeds; ++s) {
        before["m" + std::to_string(m)].push_back(noise(random));
        after["m" + std::to_string(m)].push_back(noise(random));
      }
    }
    alarms += CompareScenario("s.yaml", Seeds(before, {.abs = 0}), Runs(after)).Failed();
  }
  return static_cast<double>(alarms) / trials;
}

TEST(MetricComparison, BonferroniHoldsTheFamilyWiseFalseAlarmRate) {
  // 20 metrics, 4 and 8 seeds a side, 2000 unchanged checks each: at most the 1 %
  // family-wise rate plus three standard errors (0.0067).
  for (int seeds : {4, 8}) {
    const double rate = FamilyFalseAlarms(2000, 20, seeds);
    std::printf("%d seeds: family-wise false-alarm rate %.4f\n", seeds, rate);
    EXPECT_LE(rate, kFamilyFalseAlarm + 0.0067) << seeds << " seeds";
  }
}

}  // namespace
}  // namespace swarmsim::cli
