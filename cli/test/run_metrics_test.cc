// A run's metrics as the check sees them: every number by its dotted path, and the
// class (count, time, rate, value, host) that picks its default tolerance.
#include "swarmsim/cli/run_metrics.h"

#include <gtest/gtest.h>

#include "swarmsim/cli/catalogue.h"

namespace swarmsim::cli {
namespace {

using scenario::MetricKind;

TEST(RunMetrics, EveryNumberByDottedPathArraysByIndex) {
  const auto metrics = nlohmann::json::parse(R"({
    "events": 110,
    "engine": {"collisions": 0, "energy_wh": [4.5, 4.25], "min_separation_m": null,
               "model": "ode_rigid_body"},
    "muscop": {"wait_s_mean": [0.06, 0.04], "agents": [{"alive": true, "sent": {"hello": 2}}]}
  })");
  const std::map<std::string, double> expected{
      {"engine.collisions", 0},          {"engine.energy_wh.0", 4.5},
      {"engine.energy_wh.1", 4.25},      {"events", 110},
      {"muscop.agents.0.sent.hello", 2}, {"muscop.wait_s_mean.0", 0.06},
      {"muscop.wait_s_mean.1", 0.04}};
  EXPECT_EQ(NumericLeaves(metrics), expected);
}

class MetricClassesTest : public ::testing::Test {
 protected:
  // Take-off under its own name, MUSCOP and heartbeat.
  const scenario::Scenario scenario_ = ScenarioCatalogue().LoadFromString(
      "uavs: {count: 2}\n"
      "modules:\n"
      "  - {module: takeoff, name: climb}\n"
      "  - {module: heartbeat}\n",
      "classes.yaml");
  const MetricClasses classes_{scenario_, ScenarioCatalogue()};

  MetricClass Of(const std::string& path, const nlohmann::json& leaf = 1.5) const {
    return classes_.Of(path, leaf);
  }
};

TEST_F(MetricClassesTest, AModuleMetricHasTheKindItsDescriptorDeclares) {
  EXPECT_EQ(Of("climb.plan.takeoff_time_s").kind, MetricKind::kTime);
  EXPECT_EQ(Of("climb.agents.3.in_slot_s").kind, MetricKind::kTime);  // agents[].in_slot_s
  EXPECT_EQ(Of("climb.plan.planning_cpu_s").kind, MetricKind::kHost);
  EXPECT_EQ(Of("heartbeat.delivery_ratio").kind, MetricKind::kRate);
  EXPECT_EQ(Of("heartbeat.heartbeats_received", 13500.0).kind, MetricKind::kCount);
  // A declared value beats its name's time suffix.
  EXPECT_EQ(Of("heartbeat.agents.0.mean_latency_ms").kind, MetricKind::kValue);
}

TEST_F(MetricClassesTest, ADeclaredTimeKeepsTheUnitOfItsName) {
  EXPECT_EQ(Of("climb.plan.takeoff_time_s").units_per_s, 1);
  EXPECT_EQ(Of("heartbeat.agents.0.mean_latency_ms").units_per_s, 1);
}

TEST_F(MetricClassesTest, OtherMetricsAreClassedByName) {
  const MetricClass delay = Of("netsim.mean_delay_ms");
  EXPECT_EQ(delay.kind, MetricKind::kTime);
  EXPECT_EQ(delay.units_per_s, 1e3);
  EXPECT_EQ(Of("netsim.delivery_ratio").kind, MetricKind::kRate);
  EXPECT_EQ(Of("engine.collisions", 0).kind, MetricKind::kCount);
  EXPECT_EQ(Of("engine.energy_wh.1").kind, MetricKind::kValue);
  EXPECT_EQ(Of("events", 110).kind, MetricKind::kCount);
  EXPECT_EQ(Of("netsim.frames_generated", 5).kind, MetricKind::kCount);  // "rate" is no word here
  // The master's own copy of the plan, not declared: CPU time by its name.
  EXPECT_EQ(Of("climb.agents.1.plan.planning_cpu_s").kind, MetricKind::kHost);
  EXPECT_EQ(Of("python.agents.0.wall_time_s").kind, MetricKind::kHost);
}

TEST_F(MetricClassesTest, RunsCollectOneValuePerSeedAndLeaveHostMeasurementsOut) {
  ScenarioRuns runs;
  for (double t : {31.2, 31.5}) {
    runs.Add({{"climb", {{"plan", {{"takeoff_time_s", t}, {"planning_cpu_s", 0.001}}}}}}, classes_);
  }
  ASSERT_EQ(runs.metrics.size(), 1u);
  const MetricSamples& takeoff = runs.metrics.at("climb.plan.takeoff_time_s");
  EXPECT_EQ(takeoff.metric.kind, MetricKind::kTime);
  EXPECT_EQ(takeoff.values, (std::vector<double>{31.2, 31.5}));
}

}  // namespace
}  // namespace swarmsim::cli
