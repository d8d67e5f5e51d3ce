// The mid-air reconfiguration (thesis §7.1) through engine, netsim and the
// take-off and reconfiguration agents: 9 UAVs take off into a line 10 m apart and
// become a compact mesh 10 m apart (Tables 7.1-7.2). The engine watches every
// pair on the truth at the physics rate (engine.near_miss_m = 5 m, the thesis's
// potential collision).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

struct ReconfigRun {
  std::string out;
  nlohmann::json run;
};

ReconfigRun RunReconfig(const std::string& scenario, const std::string& tag = "") {
  std::string out = FreshDir("reconfig_" + scenario + tag);
  CommandResult r = Swarmsim("run " + std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/reconfig/" +
                             scenario + ".yaml --quiet --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return {out, nlohmann::json::parse(ReadFile(out + "/run.json"))};
}

// Distinct UAV pairs the engine saw closer than near_miss_m.
std::set<std::pair<int, int>> ClosePairs(const std::string& out) {
  std::set<std::pair<int, int>> pairs;
  for (const auto& e : Events(out, "near_miss")) {
    const int a = e["uav"].get<int>(), b = e["other_uav"].get<int>();
    pairs.insert({std::min(a, b), std::max(a, b)});
  }
  return pairs;
}

TEST(Reconfig, ApproachDTakesNineUavsFromLineToMeshNeverCloserThanFiveMetres) {
  const ReconfigRun r = RunReconfig("linear_to_mesh_d");
  const auto& engine = r.run["metrics"]["engine"];
  const auto& m = r.run["metrics"]["reconfig"];
  EXPECT_TRUE(r.run["ended_early"].get<bool>());  // every UAV reconfigured and landed
  EXPECT_EQ(engine["near_misses"], 0);
  EXPECT_TRUE(engine["min_separation_m"].is_null());  // no pair ever closer than 5 m
  EXPECT_EQ(engine["collisions"], 0);
  EXPECT_EQ(engine["commands_rejected_not_owner"], 0);
  EXPECT_EQ(m["uavs_finished"], 9);
  EXPECT_EQ(m["plan"]["planned_potential_collisions"], 0);
  // Move_Z climbs the top layer 3 x 5 m at 2 m/s: 7.5 s plus acceleration and an ack round
  // (thesis eq. 7.2: eps 1.5 s; Table 7.2 D: 8.6 s).
  for (int stage : {0, 2}) {
    EXPECT_GT(m["stage_s"][stage].get<double>(), 7.5);
    EXPECT_LT(m["stage_s"][stage].get<double>(), 11.0);
  }
  EXPECT_GT(m["stage_s"][1].get<double>(), 3.0);
  // Every UAV lands in its mesh slot, 10 m from its nearest neighbour.
  const auto landed = Events(r.out, "reconfig_landed");
  ASSERT_EQ(landed.size(), 9u);
  std::map<int, std::array<double, 2>> at;
  for (const auto& e : landed) at[e["uav"].get<int>()] = {e["position_m"][0], e["position_m"][1]};
  for (const auto& a : m["agents"]) {
    const auto& p = at.at(a["uav"].get<int>());
    EXPECT_LT(
        std::hypot(p[0] - a["target_m"][0].get<double>(), p[1] - a["target_m"][1].get<double>()),
        1.0);
  }
  for (const auto& [i, p] : at) {
    double nearest = 1e9;
    for (const auto& [j, q] : at) {
      if (i != j) nearest = std::min(nearest, std::hypot(p[0] - q[0], p[1] - q[1]));
    }
    EXPECT_NEAR(nearest, 10.0, 1.0) << "UAV " << i;
  }
  EXPECT_EQ(Events(r.out, "touchdown").size(), 9u);
  // Deterministic: the same scenario gives the same run.
  const ReconfigRun again = RunReconfig("linear_to_mesh_d", "_again");
  EXPECT_EQ(ReadFile(r.out + "/events.jsonl"), ReadFile(again.out + "/events.jsonl"));
  EXPECT_EQ(ReadFile(r.out + "/trajectories.csv"), ReadFile(again.out + "/trajectories.csv"));
}

TEST(Reconfig, ApproachCWithoutLayersBringsTwoPairsCloserThanFiveMetres) {
  const ReconfigRun r = RunReconfig("linear_to_mesh_c");
  const auto& m = r.run["metrics"]["reconfig"];
  EXPECT_TRUE(r.run["ended_early"].get<bool>());
  EXPECT_EQ(m["uavs_finished"], 9);
  EXPECT_EQ(ClosePairs(r.out).size(), 2u);  // thesis Table 7.1, C: 2
  EXPECT_EQ(m["plan"]["planned_potential_collisions"], 2);
  EXPECT_LT(r.run["metrics"]["engine"]["min_separation_m"].get<double>(), 5.0);
  // Without layers the vertical stages are only acknowledgement rounds (thesis: ~0.4 s).
  EXPECT_LT(m["stage_s"][0].get<double>(), 1.5);
  EXPECT_LT(m["stage_s"][2].get<double>(), 1.5);
}

TEST(Reconfig, StartsAtTheTriggerTimeAndCompletesOverALossyChannel) {
  std::string out = FreshDir("reconfig_lossy");
  CommandResult c =
      Swarmsim("run " + TestScenario("reconfig_lossy.yaml") + " --quiet --out " + out);
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const nlohmann::json run = nlohmann::json::parse(ReadFile(out + "/run.json"));
  EXPECT_TRUE(run["ended_early"].get<bool>());
  EXPECT_LT(run["metrics"]["netsim"]["delivery_ratio"].get<double>(),
            0.85);  // the channel is lossy
  EXPECT_EQ(run["metrics"]["reconfig"]["uavs_finished"], 9);
  EXPECT_EQ(run["metrics"]["engine"]["near_misses"], 0);
  EXPECT_DOUBLE_EQ(run["metrics"]["reconfig"]["trigger_s"].get<double>(), 60.0);
}

TEST(Reconfig, MuscopHandsTheSwarmOverMidMissionAndFliesOnInTheNewFormation) {
  const ReconfigRun r = RunReconfig("muscop_linear_to_mesh");
  const auto& metrics = r.run["metrics"];
  EXPECT_TRUE(r.run["ended_early"].get<bool>());
  EXPECT_EQ(metrics["engine"]["near_misses"], 0);
  EXPECT_EQ(metrics["engine"]["commands_rejected_not_owner"], 0);
  EXPECT_EQ(metrics["reconfig"]["uavs_finished"], 9);
  EXPECT_EQ(metrics["muscop"]["uavs_landed"], 9);
  // Everyone comes back to MUSCOP at the same moment, heading for waypoint 2.
  const auto resumed = Events(r.out, "muscop_resume");
  ASSERT_EQ(resumed.size(), 9u);
  for (const auto& e : resumed) {
    EXPECT_EQ(e["waypoint"], 2);
    EXPECT_EQ(e["t_ns"], resumed.front()["t_ns"]);
  }
  // Waypoint 1 in the line, waypoint 2 in the mesh: 6 neighbours 10 m from the centre UAV.
  std::map<int, std::vector<std::array<double, 2>>> at;  // waypoint -> positions
  for (const auto& e : Events(r.out, "muscop_waypoint_reached")) {
    at[e["waypoint"].get<int>()].push_back({e["position_m"][0], e["position_m"][1]});
  }
  auto within = [](const std::vector<std::array<double, 2>>& p, double r_m) {
    int most = 0;
    for (const auto& a : p) {
      int n = 0;
      for (const auto& b : p) n += &a != &b && std::hypot(a[0] - b[0], a[1] - b[1]) < r_m;
      most = std::max(most, n);
    }
    return most;
  };
  ASSERT_EQ(at[1].size(), 9u);
  ASSERT_EQ(at[2].size(), 9u);
  EXPECT_EQ(within(at[1], 11.0), 2);  // a line: two neighbours at most
  EXPECT_EQ(within(at[2], 11.0), 6);  // a mesh: the centre has six
}

// A `module: python` ground station sends `reconfigure` on the bus at 55.5 s; the swarm
// hovers in its line until then and the master plans in the very next step.
TEST(Reconfig, ACommandOnTheBusStartsTheReconfigurationRightAfterItWasSent) {
  const ReconfigRun r = RunReconfig("command_linear_to_mesh_d");
  const auto& m = r.run["metrics"]["reconfig"];
  EXPECT_TRUE(r.run["ended_early"].get<bool>());
  EXPECT_DOUBLE_EQ(m["command_sent_s"].get<double>(), 55.5);
  EXPECT_GT(m["trigger_s"].get<double>(), 55.5);
  EXPECT_LE(m["trigger_s"].get<double>(),
            55.5 + 0.0101);  // one 10 ms step: the lockstep's delivery
  const auto plans = Events(r.out, "reconfig_plan");
  ASSERT_EQ(plans.size(), 1u);
  EXPECT_GT(plans[0]["t_s"].get<double>(), 55.5);
  EXPECT_LT(Events(r.out, "reconfig_start").back()["t_s"].get<double>(),
            50.0);  // it waited, hovering
  ASSERT_EQ(Events(r.out, "command_received").size(), 1u);
  EXPECT_EQ(r.run["metrics"]["engine"]["near_misses"], 0);  // approach D: no pair under 5 m
  EXPECT_EQ(m["uavs_finished"], 9);
  const ReconfigRun again = RunReconfig("command_linear_to_mesh_d", "_again");
  EXPECT_EQ(ReadFile(again.out + "/events.jsonl"), ReadFile(r.out + "/events.jsonl"));
  EXPECT_EQ(ReadFile(again.out + "/trajectories.csv"), ReadFile(r.out + "/trajectories.csv"));
}

// The command reaches MUSCOP in the step after the master released waypoint 2, before the
// slaves heard the release: the master hands itself over on its way to waypoint 2, the
// slaves at waypoint 1. They reconfigure together and fly on in the mesh, none left behind.
TEST(Reconfig, ACommandMidMissionTakesAlongSlavesThatHaveNotHeardTheLatestRelease) {
  const ReconfigRun r = RunReconfig("muscop_command");
  const auto& metrics = r.run["metrics"];
  EXPECT_TRUE(r.run["ended_early"].get<bool>());
  const auto handed = Events(r.out, "muscop_reconfigure");
  ASSERT_EQ(handed.size(), 9u);
  std::set<int> waypoints;
  for (const auto& e : handed) {
    EXPECT_EQ(e["t_ns"], handed.front()["t_ns"]);
    EXPECT_GT(e["t_s"].get<double>(), 63.29);
    waypoints.insert(e["waypoint"].get<int>());
  }
  EXPECT_EQ(waypoints,
            (std::set<int>{1, 2}));  // the master had released 2, the slaves not heard it
  EXPECT_EQ(metrics["reconfig"]["uavs_finished"], 9);
  EXPECT_EQ(metrics["engine"]["near_misses"], 0);
  EXPECT_EQ(metrics["engine"]["commands_rejected_not_owner"], 0);
  EXPECT_EQ(metrics["muscop"]["uavs_landed"], 9);
  std::vector<std::array<double, 2>> at2;
  for (const auto& e : Events(r.out, "muscop_waypoint_reached")) {
    if (e["waypoint"] == 2) at2.push_back({e["position_m"][0], e["position_m"][1]});
  }
  ASSERT_EQ(at2.size(), 9u);
  int most = 0;  // neighbours within 11 m: the mesh's centre has six
  for (const auto& a : at2) {
    int n = 0;
    for (const auto& b : at2) n += &a != &b && std::hypot(a[0] - b[0], a[1] - b[1]) < 11.0;
    most = std::max(most, n);
  }
  EXPECT_EQ(most, 6);
}

}  // namespace
}  // namespace swarmsim::testing
