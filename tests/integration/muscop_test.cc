// MUSCOP with the resilience mechanism (thesis ch. 6) through engine, netsim and
// the MUSCOP agents, on the thesis's set (scenarios/muscop/): 4 UAVs in line 50 m
// apart, 10 m/s, 4 waypoints. The overhead of a failure is the change of the mean
// wait at the waypoint against the failure-free control run (Tables 6.1-6.3):
// TimeToLive at 0 m, nothing at 200 m, in between at 15 m (eq. 6.1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "muscop_run.h"
#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

constexpr double kTimeToLiveS = 5.0;

// The control run, once for every test of this file.
const MuscopRun& Control() {
  // ctest runs each test in its own process, several at once: each makes its own
  // control run in its own folder.
  static const MuscopRun control = RunMuscop("control", "_" + std::to_string(::getpid()));
  return control;
}

// Extra mean wait at `waypoint` against the control run [s].
double Overhead(const MuscopRun& run, int waypoint) {
  return run.metrics["wait_s_mean"][waypoint].get<double>() - Control().metrics["wait_s_mean"][waypoint].get<double>();
}

TEST(Muscop, WithoutFailuresEveryUavVisitsEveryWaypointInFormationAndLands) {
  const MuscopRun& r = Control();
  EXPECT_TRUE(r.run["ended_early"].get<bool>());  // every agent done before duration_s
  EXPECT_EQ(r.metrics["uavs_landed"], 4);
  EXPECT_EQ(r.metrics["master_changes"], 0);
  EXPECT_EQ(r.metrics["sub_swarms"], nlohmann::json::parse(R"([{"master": 1, "uavs": [0, 1, 2, 3]}])"));
  EXPECT_EQ(r.run["metrics"]["engine"]["crashes"], 0);
  EXPECT_EQ(r.run["metrics"]["engine"]["commands_rejected_not_owner"], 0);
  EXPECT_EQ(Events(r.out, "touchdown").size(), 4u);
  // Each UAV reaches each waypoint at its formation offset: 50 m east of its left neighbour.
  std::map<int, std::map<int, nlohmann::json>> at;  // waypoint -> uav -> position
  for (const auto& e : Events(r.out, "muscop_waypoint_reached")) at[e["waypoint"]][e["uav"]] = e["position_m"];
  ASSERT_EQ(at.size(), 4u);
  for (const auto& [wp, uavs] : at) {
    ASSERT_EQ(uavs.size(), 4u) << "waypoint " << wp;
    for (int i = 1; i < 4; ++i) {
      const auto& a = uavs.at(i - 1);
      const auto& b = uavs.at(i);
      EXPECT_NEAR(b[0].get<double>() - a[0].get<double>(), 50.0, 1.0) << "waypoint " << wp << " uav " << i;
      EXPECT_NEAR(b[1].get<double>() - a[1].get<double>(), 0.0, 1.0) << "waypoint " << wp << " uav " << i;
      EXPECT_NEAR(b[2].get<double>(), 30.0, 1.0);
    }
  }
  // The control waits are short: the swarm arrives together.
  for (int wp = 1; wp < 4; ++wp) EXPECT_LT(r.metrics["wait_s_mean"][wp].get<double>(), 1.0) << wp;
  // The slaves land near the master (thesis): within landing_scale (0.2) of their 50/100 m offsets.
  for (const auto& e : Events(r.out, "muscop_landed")) {
    EXPECT_LT(std::abs(e["position_m"][0].get<double>() - at[3][1][0].get<double>()), 21.0) << e;
  }
}

struct Case {
  const char* scenario;
  int waypoint;       // where the (last) failure is felt
  int survivors;
  int final_master;
  int drops;          // muscop_uav_dropped events: each survivor drops each failed UAV
};

class MuscopFailure : public ::testing::TestWithParam<Case> {};

TEST_P(MuscopFailure, OverheadFollowsEquation61AndTheRestLands) {
  const Case c = GetParam();
  const std::string s = c.scenario;
  const MuscopRun r = RunMuscop(s);
  // Scenario E: the backup fails at waypoint 1, the master at waypoint 2; both count.
  const std::vector<int> felt = c.waypoint == 2 ? std::vector<int>{1, 2} : std::vector<int>{c.waypoint};
  for (int wp : felt) {
    const double overhead_s = Overhead(r, wp);
    std::printf("muscop %s: overhead at waypoint %d = %.3f s (mission time %+.3f s)\n", c.scenario, wp, overhead_s,
                r.metrics["mission_time_s"].get<double>() - Control().metrics["mission_time_s"].get<double>());
    if (s.ends_with("_0m")) {
      EXPECT_NEAR(overhead_s, kTimeToLiveS, 0.5) << "waypoint " << wp;
    } else if (s.ends_with("_200m")) {
      EXPECT_LT(std::abs(overhead_s), 0.5) << "waypoint " << wp;
    } else {  // 15 m: TTL - t, t the time from the failure to the arrival (eq. 6.1)
      EXPECT_GT(overhead_s, 0.5) << "waypoint " << wp;
      EXPECT_LT(overhead_s, kTimeToLiveS - 0.5) << "waypoint " << wp;
    }
  }
  // Waypoints with no failure cost nothing.
  for (int wp = 0; wp < 4; ++wp) {
    if (std::find(felt.begin(), felt.end(), wp) == felt.end()) {
      EXPECT_LT(std::abs(Overhead(r, wp)), 0.5) << wp;
    }
  }
  EXPECT_EQ(r.metrics["uavs_landed"], c.survivors);
  EXPECT_EQ(r.metrics["uavs_out_of_mission"], 4 - c.survivors);
  ASSERT_EQ(r.metrics["sub_swarms"].size(), 1u) << r.metrics["sub_swarms"];
  EXPECT_EQ(r.metrics["sub_swarms"][0]["master"], c.final_master);
  EXPECT_EQ(r.metrics["sub_swarms"][0]["uavs"].size(), static_cast<std::size_t>(c.survivors));
  EXPECT_EQ(Events(r.out, "muscop_uav_dropped").size(), static_cast<std::size_t>(c.drops));
}

// UAV 1 is the master, 2 its backup, 0 and 3 slaves.
INSTANTIATE_TEST_SUITE_P(
    Thesis, MuscopFailure,
    ::testing::Values(Case{"a_0m", 1, 3, 1, 3}, Case{"a_15m", 1, 3, 1, 3}, Case{"a_200m", 1, 3, 1, 3},
                      Case{"b_0m", 1, 3, 2, 3}, Case{"b_15m", 1, 3, 2, 3}, Case{"b_200m", 1, 3, 2, 3},
                      Case{"c_0m", 1, 2, 1, 4}, Case{"c_15m", 1, 2, 1, 4}, Case{"c_200m", 1, 2, 1, 4},
                      Case{"d_0m", 1, 2, 0, 4}, Case{"d_15m", 1, 2, 0, 4}, Case{"d_200m", 1, 2, 0, 4},
                      Case{"e_0m", 2, 2, 0, 5}, Case{"e_15m", 2, 2, 0, 5}, Case{"e_200m", 2, 2, 0, 5}),
    [](const ::testing::TestParamInfo<Case>& test) { return std::string(test.param.scenario); });

TEST(Muscop, TheOverheadGrowsAsTheFailureComesCloserToTheWaypoint) {
  const double far = Overhead(RunMuscop("b_200m", "_order"), 1);
  const double near = Overhead(RunMuscop("b_15m", "_order"), 1);
  const double at = Overhead(RunMuscop("b_0m", "_order"), 1);
  EXPECT_LT(far, near);
  EXPECT_LT(near, at);
}

TEST(Muscop, APartitionedSwarmCarriesOnAsIndependentSubSwarms) {
  // 3 UAVs 100 m apart, radio range 150 m: the ends hear only the master, which fails.
  const MuscopRun r = RunMuscop("split_2");
  EXPECT_EQ(r.metrics["sub_swarms"],
            nlohmann::json::parse(R"([{"master": 1, "uavs": [1]}, {"master": 2, "uavs": [2]}])"));
  EXPECT_EQ(r.metrics["uavs_landed"], 2);
  EXPECT_EQ(r.metrics["master_changes"], 2);  // each end promotes itself
  std::map<int, double> last_arrival_s;
  for (const auto& e : Events(r.out, "muscop_waypoint_reached")) {
    if (e["waypoint"] == 3) last_arrival_s[e["uav"]] = e["t_s"].get<double>();
  }
  ASSERT_EQ(last_arrival_s.size(), 2u);
  EXPECT_LT(std::abs(last_arrival_s[1] - last_arrival_s[2]), 0.5);  // Fig. 6.6: < 500 ms
}

TEST(Muscop, AUavWhoseRadioGoesOffFinishesAloneAndTheOthersWithoutIt) {
  // Slave 3's radio goes off between waypoints 0 and 1; it keeps flying, hears nobody.
  const MuscopRun r = RunMuscop("a_radio_off");
  EXPECT_EQ(r.metrics["sub_swarms"],
            nlohmann::json::parse(R"([{"master": 1, "uavs": [0, 1, 2]}, {"master": 3, "uavs": [3]}])"));
  EXPECT_EQ(r.metrics["uavs_landed"], 4);
  EXPECT_LT(std::abs(Overhead(r, 1)), 0.5);  // silent for 14 s before waypoint 1: no wait
}

TEST(Muscop, AQgcMissionFileFliesLikeTheSameMissionFromTheScenario) {
  const MuscopRun r = RunMuscop("qgc_control");
  EXPECT_EQ(r.metrics["uavs_landed"], 4);
  ASSERT_EQ(r.metrics["wait_s_mean"].size(), 4u);  // take-off item + 4 waypoints + RTL = 4 waypoints
  EXPECT_NEAR(r.metrics["mission_time_s"].get<double>(), Control().metrics["mission_time_s"].get<double>(), 1.0);
}

TEST(Muscop, TakesTheSwarmOverFromTheTakeoffAndFliesTheMission) {
  const MuscopRun r = RunMuscop("handover");
  EXPECT_TRUE(r.run["ended_early"].get<bool>());
  EXPECT_EQ(Events(r.out, "hand_over").size(), 4u);
  EXPECT_EQ(Events(r.out, "muscop_start").size(), 4u);
  EXPECT_EQ(Events(r.out, "muscop_waypoint_reached").size(), 16u);
  EXPECT_EQ(r.metrics["uavs_landed"], 4);
  EXPECT_EQ(r.metrics["master_changes"], 0);
  EXPECT_EQ(r.run["metrics"]["engine"]["commands_rejected_not_owner"], 0);
  EXPECT_EQ(r.run["metrics"]["engine"]["crashes"], 0);
  // The take-off's master-candidate order: its first candidate is MUSCOP's master.
  const auto starts = Events(r.out, "muscop_start");
  for (const auto& e : starts) EXPECT_EQ(e["master"], starts[0]["master"]);
  EXPECT_EQ(r.metrics["sub_swarms"].size(), 1u);
  EXPECT_EQ(r.metrics["sub_swarms"][0]["master"], starts[0]["master"]);
}

TEST(Muscop, RepeatedRunsAreBitIdentical) {
  const MuscopRun a = RunMuscop("d_0m", "_rep_a");
  const MuscopRun b = RunMuscop("d_0m", "_rep_b");
  ExpectBitIdentical(a, b);
}

}  // namespace
}  // namespace swarmsim::testing
