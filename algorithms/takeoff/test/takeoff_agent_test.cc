// The distributed take-off agents in the test bed (engine, channel and agents in one
// process), thesis ch. 5: every UAV ends in its slot, and a step of the plan takes
// off only once the previous step is in its slots (semi-simultaneous batches never
// overlap; sequential UAVs go one at a time).
#include "swarmsim/takeoff/takeoff_agent.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "swarmsim/agent/test_bed.h"
#include "swarmsim/takeoff/descriptor.h"
#include "swarmsim/takeoff/host.h"

namespace swarmsim::takeoff {
namespace {

// 9 UAVs on a 10 m grid into a 20 m matrix at 30 m.
std::string Scenario(const std::string& procedure) {
  return agent::RtkScenario(/*seed=*/11, /*duration_s=*/400,
                            "{count: 9, layout: grid, spacing_m: 10}", "near_miss_m: 8",
                            R"(
  - module: takeoff
    params: {air_shape: matrix, air_spacing_m: 20, altitude_m: 30, procedure: )" +
                                procedure + "}\n");
}

struct Steps {
  std::map<int, TimeNs> released;                // step -> release time
  std::map<int, std::map<int, TimeNs>> in_slot;  // step -> uav -> in-slot time
  std::map<int, int> step_of;                    // uav -> step
};

Steps StepsOf(const agent::TestBedRun& run) {
  Steps s;
  for (const agent::LoggedEvent* e : run.Events("takeoff_step_released"))
    s.released[e->detail["step"].get<int>()] = e->t_ns;
  for (const agent::LoggedEvent* e : run.Events("takeoff_in_slot")) {
    s.in_slot[e->detail["step"].get<int>()][e->uav] = e->t_ns;
    s.step_of[e->uav] = e->detail["step"].get<int>();
  }
  return s;
}

// Every UAV's truth position at the end of the run is within 1 m of its slot.
void ExpectEveryUavInItsSlot(const agent::TestBedRun& run) {
  const auto in_slot = run.Events("takeoff_in_slot");
  ASSERT_EQ(in_slot.size(), 9u);
  for (const agent::LoggedEvent* e : in_slot) {
    const auto& p = run.states.back().uavs[static_cast<std::size_t>(e->uav)].truth.position_m;
    const Vec3 slot(e->detail["slot_m"][0].get<double>(), e->detail["slot_m"][1].get<double>(),
                    e->detail["slot_m"][2].get<double>());
    EXPECT_LT((ToVec3(p) - slot).norm(), 1.0) << "UAV " << e->uav;
  }
  EXPECT_EQ(run.Metrics("takeoff")["uavs_in_slot"], 9);
  EXPECT_EQ(run.Metrics("engine")["near_misses"], 0);
  EXPECT_EQ(run.Metrics("engine")["collisions"], 0);
}

// Step k is released only after every UAV of step k-1 is in its slot, and no UAV of
// step k leaves the ground before its release.
void ExpectStepsInTurn(const agent::TestBedRun& run, const Steps& s) {
  for (const auto& [step, t_release] : s.released) {
    if (step > 0) {
      for (const auto& [uav, t] : s.in_slot.at(step - 1))
        EXPECT_LE(t, t_release) << "UAV " << uav << " of step " << step - 1;
    }
  }
  for (const swarm_state_t& state : run.states) {
    for (const uav_state_t& u : state.uavs) {
      const int step = s.step_of.at(u.id);
      if (state.header.t_ns < s.released.at(step)) {
        ASSERT_LT(u.truth.position_m[2], 0.5)
            << "UAV " << u.id << " of step " << step << " airborne at " << state.header.t_ns;
      }
    }
  }
}

TEST(TakeoffAgent, SemiSimultaneousBatchesNeverOverlapAndEveryUavEndsInItsSlot) {
  const agent::TestBed bed({{&Descriptor(), MakeHost}});
  const agent::TestBedRun run = bed.Run(Scenario("semi_simultaneous"));
  ExpectEveryUavInItsSlot(run);
  const Steps s = StepsOf(run);
  const nlohmann::json& plan = run.Metrics("takeoff")["plan"];
  EXPECT_EQ(plan["procedure"], "semi_simultaneous");
  EXPECT_EQ(plan["uavs"], 9);
  EXPECT_EQ(s.released.size(), plan["steps"].get<std::size_t>());
  EXPECT_LT(s.released.size(), 9u);  // some UAVs fly together
  ExpectStepsInTurn(run, s);
  EXPECT_EQ(run.Events("takeoff_complete").size(), 1u);
}

TEST(TakeoffAgent, SequentialUavsTakeOffOneAtATime) {
  const agent::TestBed bed({{&Descriptor(), MakeHost}});
  const agent::TestBedRun run = bed.Run(Scenario("sequential"));
  ExpectEveryUavInItsSlot(run);
  const Steps s = StepsOf(run);
  ASSERT_EQ(s.released.size(), 9u);
  for (const auto& [step, uavs] : s.in_slot) EXPECT_EQ(uavs.size(), 1u) << "step " << step;
  ExpectStepsInTurn(run, s);
}

}  // namespace
}  // namespace swarmsim::takeoff
