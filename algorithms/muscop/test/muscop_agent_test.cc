// The MUSCOP agents in the test bed (engine, channel and agents in one process), on
// the thesis's set (§6.3): 4 UAVs in line 50 m apart, 10 m/s, 4 waypoints. The swarm
// visits every waypoint in order and lands; when the master fails, the resilience
// mechanism (§6.2, Algorithm 6.1) makes the backup the master once the old one has
// been silent for TimeToLive, and the others land with it.
#include "swarmsim/muscop/muscop_agent.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "swarmsim/agent/test_bed.h"
#include "swarmsim/muscop/descriptor.h"
#include "swarmsim/muscop/host.h"

namespace swarmsim::muscop {
namespace {

constexpr TimeNs kTimeToLiveNs = 5 * kNsPerS;  // params.time_to_live_s (thesis: 5 s)

// Ground start: UAV 1 is the master (closest to the centre, lower id), UAV 2 its backup.
std::string Scenario(const std::string& faults) {
  return agent::RtkScenario(/*seed=*/7, /*duration_s=*/300,
                            "{count: 4, layout: line, spacing_m: 50}", "", R"(
  - module: muscop
    params:
      start: ground
      speed_mps: 10
      waypoints:
        - {east_m: 0, north_m: 0, up_m: 30}
        - {east_m: 0, north_m: 300, up_m: 30}
        - {east_m: 150, north_m: 600, up_m: 30}
        - {east_m: 0, north_m: 900, up_m: 30}
)") + faults;
}

const agent::TestBed& Bed() {
  static const agent::TestBed bed({{&Descriptor(), MakeHost}});
  return bed;
}

// When each UAV reached each waypoint, by UAV.
std::map<int, std::vector<std::pair<int, TimeNs>>> Reached(const agent::TestBedRun& run) {
  std::map<int, std::vector<std::pair<int, TimeNs>>> reached;
  for (const agent::LoggedEvent* e : run.Events("muscop_waypoint_reached"))
    reached[e->uav].emplace_back(e->detail["waypoint"].get<int>(), e->t_ns);
  return reached;
}

TEST(MuscopAgent, TheSwarmVisitsEveryWaypointInOrderAndLands) {
  const agent::TestBedRun run = Bed().Run(Scenario(""));
  EXPECT_TRUE(run.result.ended_early);
  const auto reached = Reached(run);
  ASSERT_EQ(reached.size(), 4u);
  for (const auto& [uav, visits] : reached) {
    ASSERT_EQ(visits.size(), 4u) << "UAV " << uav;
    for (int k = 0; k < 4; ++k) EXPECT_EQ(visits[k].first, k) << "UAV " << uav;
  }
  // Waypoint k+1 is released (by the master) only once every UAV has reached waypoint k.
  for (const agent::LoggedEvent* e : run.Events("muscop_release")) {
    EXPECT_EQ(e->uav, 1);
    const int k = e->detail["waypoint"].get<int>() - 1;
    for (const auto& [uav, visits] : reached) EXPECT_LE(visits[k].second, e->t_ns) << "UAV " << uav;
  }
  const nlohmann::json& m = run.Metrics("muscop");
  EXPECT_EQ(m["uavs_landed"], 4);
  EXPECT_EQ(m["master_changes"], 0);
  for (const auto& a : m["agents"]) EXPECT_EQ(a["stage"], "done");
  EXPECT_EQ(run.Events("touchdown").size(), 4u);
  EXPECT_EQ(run.Metrics("engine")["crashes"], 0);
}

TEST(MuscopAgent, AFailedMasterIsReplacedByItsBackupAfterTimeToLiveAndTheRestLands) {
  // Scenario B of the thesis: the master fails as it reaches waypoint 1.
  const agent::TestBedRun run = Bed().Run(
      Scenario("faults:\n  - {uav: 1, kind: motor_failure, near_waypoint_m: 0, goto_index: 2, "
               "goto_module: muscop}\n"));
  const auto faults = run.Events("fault");
  ASSERT_EQ(faults.size(), 1u);
  const TimeNs t_fail = faults[0]->t_ns;
  const auto changes = run.Events("muscop_master_change");
  ASSERT_EQ(changes.size(), 3u);  // every survivor
  for (const agent::LoggedEvent* e : changes) {
    EXPECT_EQ(e->detail["from"], 1);
    EXPECT_EQ(e->detail["to"], 2);
    EXPECT_EQ(e->detail["waypoint"], 1);
    // The old master is dropped once silent for TimeToLive, not before and not much later.
    EXPECT_GE(e->t_ns - t_fail, kTimeToLiveNs - 500 * kNsPerMs) << "UAV " << e->uav;
    EXPECT_LE(e->t_ns - t_fail, kTimeToLiveNs + 500 * kNsPerMs) << "UAV " << e->uav;
  }
  // The new master releases the next waypoints.
  for (const agent::LoggedEvent* e : run.Events("muscop_release")) {
    if (e->detail["waypoint"].get<int>() >= 2) {
      EXPECT_EQ(e->uav, 2);
    }
  }
  const nlohmann::json& m = run.Metrics("muscop");
  EXPECT_EQ(m["uavs_landed"], 3);
  EXPECT_EQ(m["uavs_out_of_mission"], 1);
  EXPECT_EQ(m["sub_swarms"], nlohmann::json::parse(R"([{"master": 2, "uavs": [0, 2, 3]}])"));
  EXPECT_EQ(m["agents"][1]["stage"], "out_of_mission");
  // The wait at waypoint 1 grows by TimeToLive (thesis Table 6.1, 0 m).
  const double wait_s = m["wait_s_mean"][1].get<double>();
  EXPECT_NEAR(wait_s, NsToSeconds(kTimeToLiveNs), 0.5 + 1.0);
  EXPECT_EQ(run.Events("touchdown").size(), 3u);
}

// 30 UAVs on a 12 m ground grid with the engine's default 1.5 m GNSS error climb to
// 10 m and land at once near their master, with the default landing parameters. With
// landing_scale 0.2 alone they would aim 2.4 m apart, and the GNSS errors put some on
// top of each other; the default landing spacing keeps them apart.
TEST(MuscopAgent, ThirtyUavsLandWithTheDefaultsWithoutTouching) {
  const agent::TestBedRun run = Bed().Run(R"(
seed: 3
duration_s: 120
uavs: {count: 30, layout: grid, spacing_m: 12}
radio: {model: ideal}
modules:
  - module: muscop
    params:
      start: ground
      waypoints:
        - {east_m: 0, north_m: 0, up_m: 10}
)");
  EXPECT_TRUE(run.result.ended_early);
  EXPECT_EQ(run.Metrics("muscop")["uavs_landed"], 30);
  int uav_contacts = 0;
  for (const agent::LoggedEvent* e : run.Events("collision")) uav_contacts += e->detail["with"] == "uav";
  EXPECT_EQ(uav_contacts, 0);
  EXPECT_EQ(run.Metrics("engine")["uav_collisions"], 0);
  EXPECT_EQ(run.Metrics("engine")["crashes"], 0);
  EXPECT_EQ(run.Events("touchdown").size(), 30u);
}

TEST(MuscopAgent, TwoRunsOfOneScenarioAreTheSame) {
  const agent::TestBedRun a = Bed().Run(Scenario(""));
  const agent::TestBedRun b = Bed().Run(Scenario(""));
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].t_ns, b.events[i].t_ns) << i;
    EXPECT_EQ(a.events[i].kind, b.events[i].kind) << i;
    EXPECT_EQ(a.events[i].detail, b.events[i].detail) << i;
  }
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t k = 0; k < a.states.size(); ++k) {
    for (std::size_t u = 0; u < a.states[k].uavs.size(); ++u) {
      for (int i = 0; i < 3; ++i)
        ASSERT_EQ(a.states[k].uavs[u].truth.position_m[i], b.states[k].uavs[u].truth.position_m[i]);
    }
  }
  EXPECT_EQ(a.metrics, b.metrics);
}

}  // namespace
}  // namespace swarmsim::muscop
