// Fault injection: motor failure, battery drain and cut-off, GNSS loss,
// waypoint-proximity triggers.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "swarmsim/engine/swarm.h"
#include "test_util.h"

namespace swarmsim::engine {
namespace {
using namespace swarmsim::engine::testing;

// UAV 0's `type` fault at `at_ns` (a motor failure: of rotor `motor`, -1 = every rotor).
Fault FaultAt(FaultType type, TimeNs at_ns, int motor = 0) {
  Fault f;
  f.type = type;
  f.motor = motor;
  f.at_ns = at_ns;
  return f;
}

// Every rotor of UAV 0 fails within `distance_m` of the target of its `goto_index`-th
// go-to (0: any), counting only `module`'s go-tos ("": all).
Fault AllRotorsNearWaypoint(double distance_m, int goto_index = 0, std::string module = "") {
  Fault f = FaultAt(FaultType::kMotorFailure, 0, -1);
  f.trigger = FaultTrigger::kNearWaypoint;
  f.distance_m = distance_m;
  f.goto_index = goto_index;
  f.goto_module = std::move(module);
  return f;
}

TEST(Faults, MotorFailureOfAllRotorsAtTwentyMetresEndsInACrash) {
  EngineConfig c = IdealConfig();
  c.faults = {FaultAt(FaultType::kMotorFailure, 2 * kNsPerS, -1)};
  Swarm s(c, {Spec({0, 0, 20})}, 1);
  const auto ev = FlyCollect(s, 10.0);
  const Event* fault = Find(ev, EventType::kFault);
  ASSERT_NE(fault, nullptr);
  EXPECT_EQ(fault->t_ns, 2 * kNsPerS);
  const Event* crash = Find(ev, EventType::kCrash);
  ASSERT_NE(crash, nullptr);
  std::printf("all-rotor failure at 20 m: crash at %.3f s, impact %.2f m/s\n", crash->t_ns * 1e-9,
              crash->speed_m_s);
  EXPECT_EQ(crash->obstacle, ObstacleKind::kTerrain);
  EXPECT_GT(crash->speed_m_s, 15.0);  // ~ free fall from 20 m
  EXPECT_TRUE(s.Metrics(0).failed);
  EXPECT_EQ(s.Truth(0).mode, FlightMode::kFailed);
  EXPECT_EQ(s.ApplyCommand("test", 0, Cmd(CommandType::kHold)).reason, RejectReason::kFailed);
}

TEST(Faults, SingleRotorFailureOnAQuadEndsInACrash) {
  Swarm s(IdealConfig(), {Spec({0, 0, 20})}, 1);
  Fly(s, 1.0);
  s.InjectFault(FaultAt(FaultType::kMotorFailure, s.TimeNs(), 2));
  const auto ev = FlyCollect(s, 15.0);
  ASSERT_NE(Find(ev, EventType::kFault), nullptr);
  const Event* crash = Find(ev, EventType::kCrash);
  ASSERT_NE(crash, nullptr);
  std::printf("one-rotor failure at 20 m: crash at %.3f s, impact %.2f m/s\n", crash->t_ns * 1e-9,
              crash->speed_m_s);
}

TEST(Faults, BatteryDrainStopsTheMotors) {
  Swarm s(IdealConfig(), {Spec({0, 0, 20})}, 1);
  s.InjectFault(FaultAt(FaultType::kBatteryDrain, kNsPerS));
  const auto ev = FlyCollect(s, 8.0);
  const Event* dep = Find(ev, EventType::kBatteryDepleted);
  ASSERT_NE(dep, nullptr);
  EXPECT_LE(dep->t_ns, kNsPerS + 100'000'000);  // next battery update
  EXPECT_NE(Find(ev, EventType::kCrash), nullptr);
}

TEST(Faults, SmallBatteryReachesCutOffInHover) {
  EngineConfig c = IdealConfig();
  c.battery.capacity_ah = 0.2;  // ~ 40 s of hover
  Swarm s(c, {Spec({0, 0, 20})}, 1);
  const auto ev = FlyCollect(s, 120.0);
  const Event* dep = Find(ev, EventType::kBatteryDepleted);
  ASSERT_NE(dep, nullptr);
  std::printf("0.2 Ah pack in hover: depleted at %.2f s (%s), energy %.3f Wh\n", dep->t_ns * 1e-9,
              dep->detail.c_str(), s.Metrics(0).energy_wh);
  EXPECT_GT(dep->t_ns, 20 * kNsPerS);
  EXPECT_GT(s.Metrics(0).energy_wh, 1.0);
}

TEST(Faults, GnssLossTriggersAFailsafeLanding) {
  EngineConfig c;  // default sensor noise
  Swarm s(c, {Spec({0, 0, 15})}, 3);
  Fly(s, 2.0);
  s.InjectFault(FaultAt(FaultType::kGnssLoss, s.TimeNs()));
  const auto ev = FlyCollect(s, 60.0);
  ASSERT_NE(Find(ev, EventType::kFault), nullptr);
  const Event* td = Find(ev, EventType::kTouchdown);
  ASSERT_NE(td, nullptr);
  EXPECT_LT(td->speed_m_s, 0.5);
  EXPECT_FALSE(s.Estimate(0).gnss_fix);
  EXPECT_FALSE(s.Truth(0).armed);
  EXPECT_TRUE(s.Truth(0).landed);
  EXPECT_LT(std::hypot(s.Truth(0).position_m.x(), s.Truth(0).position_m.y()),
            3.0);  // no position hold, little drift
}

TEST(Faults, FiresWhenWithinDistanceOfTheWaypoint) {
  Swarm s(IdealConfig(), {Spec({0, 0, 20})}, 1);
  s.InjectFault(AllRotorsNearWaypoint(15.0));
  ASSERT_TRUE(s.ApplyCommand("test", 0, Goto({100, 0, 20}, 10.0)).accepted);
  const auto ev = FlyCollect(s, 20.0);
  const Event* fault = Find(ev, EventType::kFault);
  ASSERT_NE(fault, nullptr);
  const double d = Dist(fault->position_m, {100, 0, 20});
  EXPECT_LE(d, 15.0);
  EXPECT_GT(d, 14.5);  // fired the first tick inside 15 m (10 m/s * 4 ms)
  EXPECT_NE(Find(ev, EventType::kCrash), nullptr);
  EXPECT_NE(Find(ev, EventType::kCommandAborted), nullptr);  // the go-to ends with the failure
}

TEST(Faults, GotoIndexSelectsWhichGotoTriggersAndZeroMetresIsTheArrival) {
  Swarm s(IdealConfig(), {Spec({0, 0, 20})}, 1);
  s.InjectFault(AllRotorsNearWaypoint(0.0, 2));
  ASSERT_TRUE(s.ApplyCommand("test", 0, Goto({50, 0, 20}, 10.0)).accepted);
  auto ev = FlyCollect(s, 15.0);
  EXPECT_EQ(Find(ev, EventType::kFault), nullptr);  // the first go-to completes unharmed
  ASSERT_NE(Find(ev, EventType::kCommandCompleted), nullptr);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Goto({100, 0, 20}, 10.0)).accepted);
  ev = FlyCollect(s, 15.0);
  const Event* fault = Find(ev, EventType::kFault);
  ASSERT_NE(fault, nullptr);
  EXPECT_LT(Dist(fault->position_m, {100, 0, 20}), 1.0);  // fired on the second arrival
}

TEST(Faults, GotoModuleCountsOnlyThatModulesGotos) {
  // A take-off module flies two legs, then hands over: "the mission's 2nd go-to" stays put.
  Swarm s(IdealConfig(), {Spec({0, 0, 20})}, 1);
  s.SetOwner(0, "takeoff");
  s.InjectFault(AllRotorsNearWaypoint(5.0, 2, "mission"));
  for (const Vec3& leg : {Vec3{20, 0, 20}, Vec3{40, 0, 20}}) {
    ASSERT_TRUE(s.ApplyCommand("takeoff", 0, Goto(leg, 10.0)).accepted);
    EXPECT_EQ(Find(FlyCollect(s, 10.0), EventType::kFault),
              nullptr);  // the take-off's 2nd go-to: no
  }
  s.SetOwner(0, "mission");
  ASSERT_TRUE(s.ApplyCommand("mission", 0, Goto({60, 0, 20}, 10.0)).accepted);
  EXPECT_EQ(Find(FlyCollect(s, 10.0), EventType::kFault), nullptr);  // the mission's 1st: no
  ASSERT_TRUE(s.ApplyCommand("mission", 0, Goto({100, 0, 20}, 10.0)).accepted);
  const auto ev = FlyCollect(s, 10.0);
  const Event* fault = Find(ev, EventType::kFault);
  ASSERT_NE(fault, nullptr);
  EXPECT_NEAR(Dist(fault->position_m, {100, 0, 20}), 5.0, 0.2);  // the mission's 2nd, 5 m before it
}

TEST(Faults, AFallingUavDriftsDownwind) {
  // Wind FROM the north (0 rad) blows towards -y; FROM the east (pi/2) towards -x.
  for (const double from_rad : {0.0, 1.5707963}) {
    EngineConfig c = IdealConfig();
    c.wind.mean_speed_m_s = 10.0;
    c.wind.from_direction_rad = from_rad;
    c.faults = {FaultAt(FaultType::kMotorFailure, 0, -1)};
    Swarm s(c, {Spec({0, 0, 50})}, 1);
    const auto ev = FlyCollect(s, 10.0);
    const Event* crash = Find(ev, EventType::kCrash);
    ASSERT_NE(crash, nullptr);
    std::printf("fall from 50 m in 10 m/s wind from %.2f rad: hit ground at (%.2f, %.2f)\n",
                from_rad, crash->position_m.x(), crash->position_m.y());
    const double downwind = from_rad == 0.0 ? -crash->position_m.y() : -crash->position_m.x();
    const double cross = from_rad == 0.0 ? crash->position_m.x() : crash->position_m.y();
    EXPECT_GT(downwind, 2.0);
    EXPECT_LT(std::fabs(cross), 0.5 * downwind);
  }
}

TEST(Faults, NearPositionTriggerAndInvalidFaults) {
  Swarm s(IdealConfig(), {Spec({0, 0, 20})}, 1);
  Fault f;
  f.type = FaultType::kGnssLoss;
  f.trigger = FaultTrigger::kNearPosition;
  f.position_m = Vec3(50, 0, 20);
  f.distance_m = 10.0;
  s.InjectFault(f);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Goto({100, 0, 20}, 5.0, 9)).accepted);
  const auto ev = FlyCollect(s, 15.0);
  const Event* fault = Find(ev, EventType::kFault);
  ASSERT_NE(fault, nullptr);
  EXPECT_EQ(fault->fault, FaultType::kGnssLoss);
  EXPECT_NEAR(fault->position_m.x(), 40.0, 0.1);
  const Event* aborted = Find(ev, EventType::kCommandAborted);
  ASSERT_NE(aborted, nullptr);
  EXPECT_EQ(aborted->command_id, 9u);
  EXPECT_EQ(aborted->detail, "gnss lost: failsafe land");
  Fault bad;
  bad.motor = 4;  // a quad has rotors 0..3
  EXPECT_THROW(s.InjectFault(bad), std::invalid_argument);
  bad.motor = 0;
  bad.uav = 3;
  EXPECT_THROW(s.InjectFault(bad), std::out_of_range);
}

}  // namespace
}  // namespace swarmsim::engine
