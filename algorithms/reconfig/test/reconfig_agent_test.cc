// The reconfiguration agents in the test bed (engine, channel, take-off and
// reconfiguration agents in one process), thesis §7.1: nine UAVs in line take off and
// reconfigure into a mesh; every UAV ends in its new slot, back at its altitude, and
// approach D plans no potential collision and flies none.
#include "swarmsim/reconfig/reconfig_agent.h"

#include <gtest/gtest.h>

#include <string>

#include "swarmsim/agent/test_bed.h"
#include "swarmsim/reconfig/descriptor.h"
#include "swarmsim/reconfig/host.h"
#include "swarmsim/takeoff/descriptor.h"
#include "swarmsim/takeoff/host.h"

namespace swarmsim::reconfig {
namespace {

std::string Scenario(const std::string& approach) {
  return agent::RtkScenario(/*seed=*/11, /*duration_s=*/400,
                            "{count: 9, layout: grid, spacing_m: 10}",
                            "near_miss_m: 5, descent_mps: 2.0",
                            R"(
  - module: takeoff
    params: {air_shape: linear, air_spacing_m: 10, altitude_m: 30, next_module: reconfig}
  - module: reconfig
    params: {shape: mesh, spacing_m: 10, approach: )" +
                                approach + ", sectors: 3, sector_offset_m: 5}\n");
}

const agent::TestBed& Bed() {
  static const agent::TestBed bed(
      {{&takeoff::Descriptor(), takeoff::MakeHost}, {&Descriptor(), MakeHost}});
  return bed;
}

TEST(ReconfigAgent, EveryUavEndsInItsNewSlotWithoutAPlannedOrFlownCollision) {
  const agent::TestBedRun run = Bed().Run(Scenario("D"));
  EXPECT_TRUE(run.result.ended_early);  // every UAV reconfigured and landed
  const nlohmann::json& m = run.Metrics("reconfig");
  EXPECT_EQ(m["uavs_finished"], 9);
  EXPECT_EQ(m["plan"]["uavs"], 9);
  EXPECT_EQ(m["plan"]["planned_potential_collisions"], 0);
  EXPECT_EQ(run.Metrics("engine")["near_misses"], 0);
  EXPECT_EQ(run.Metrics("engine")["collisions"], 0);
  EXPECT_EQ(run.Metrics("engine")["commands_rejected_not_owner"], 0);
  // Each UAV finished Move_Z_Initial over its target, at its take-off altitude (30 m).
  std::map<int, TimeNs> done_at;
  for (const agent::LoggedEvent* e : run.Events("reconfig_stage_done")) {
    if (e->detail["stage"] == "move_z_initial") done_at[e->uav] = e->t_ns;
  }
  ASSERT_EQ(done_at.size(), 9u);
  for (const auto& a : m["agents"]) {
    const int uav = a["uav"].get<int>();
    EXPECT_EQ(a["phase"], "done");
    const swarm_state_t* at = nullptr;
    for (const swarm_state_t& s : run.states) {
      if (s.header.t_ns >= done_at.at(uav)) {
        at = &s;
        break;
      }
    }
    ASSERT_NE(at, nullptr);
    const auto& p = at->uavs[static_cast<std::size_t>(uav)].truth.position_m;
    EXPECT_NEAR(p[0], a["target_m"][0].get<double>(), 1.0) << "UAV " << uav;
    EXPECT_NEAR(p[1], a["target_m"][1].get<double>(), 1.0) << "UAV " << uav;
    EXPECT_NEAR(p[2], 30.0, 1.0) << "UAV " << uav;
  }
  // The new slots form the mesh: every UAV has a neighbour 10 m away (spacing_m).
  for (const auto& a : m["agents"]) {
    double nearest = 1e9;
    for (const auto& b : m["agents"]) {
      if (a["uav"] == b["uav"]) continue;
      nearest = std::min(
          nearest, std::hypot(a["target_m"][0].get<double>() - b["target_m"][0].get<double>(),
                              a["target_m"][1].get<double>() - b["target_m"][1].get<double>()));
    }
    EXPECT_NEAR(nearest, 10.0, 0.01) << "UAV " << a["uav"];
  }
  EXPECT_EQ(run.Events("touchdown").size(), 9u);
}

TEST(ReconfigAgent, StagesRunInOrderAndEachWaitsForEveryUav) {
  const agent::TestBedRun run = Bed().Run(Scenario("D"));
  // A stage starts on the master only when every UAV finished the previous one.
  std::map<std::string, TimeNs> complete;  // stage -> when the master saw every ack
  for (const agent::LoggedEvent* e : run.Events("reconfig_stage_complete"))
    complete[e->detail["stage"].get<std::string>()] = e->t_ns;
  ASSERT_EQ(complete.size(), 3u);
  EXPECT_LT(complete.at("move_z"), complete.at("move_xy"));
  EXPECT_LT(complete.at("move_xy"), complete.at("move_z_initial"));
  for (const agent::LoggedEvent* e : run.Events("reconfig_stage_start")) {
    const std::string stage = e->detail["stage"].get<std::string>();
    if (stage == "move_xy") {
      EXPECT_GE(e->t_ns, complete.at("move_z")) << "UAV " << e->uav;
    }
    if (stage == "move_z_initial") {
      EXPECT_GE(e->t_ns, complete.at("move_xy")) << "UAV " << e->uav;
    }
  }
  EXPECT_EQ(run.Events("reconfig_stage_start").size(), 27u);
}

}  // namespace
}  // namespace swarmsim::reconfig
