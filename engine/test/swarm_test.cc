// Flight behaviour of the whole engine: hover, go-to, take-off, land, step
// responses, ownership, collisions. Numbers are those of docs/engine.md.
#include "swarmsim/engine/swarm.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "test_util.h"

namespace swarmsim::engine {
namespace {
using namespace swarmsim::engine::testing;

TEST(SwarmHover, HoldsWithinTwentyCentimetresWithoutWind) {
  // Take off from the ground (a real transient), then hold for 30 s.
  Swarm s(IdealConfig(), {Spec({3, -2, 0})}, 1);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kArm)).accepted);
  Command to = Cmd(CommandType::kTakeoff, 5);
  to.altitude_m = 10.0;
  ASSERT_TRUE(s.ApplyCommand("test", 0, to).accepted);
  Fly(s, 8.0);
  ASSERT_EQ(s.Truth(0).mode, FlightMode::kHold);
  double max_dev = 0.0;
  Fly(s, 30.0, [&] { max_dev = std::max(max_dev, Dist(s.Truth(0).position_m, {3, -2, 10})); });
  std::printf("hover no wind (after take-off): max deviation %.4f m\n", max_dev);
  EXPECT_LT(max_dev, 0.2);
}

TEST(SwarmHover, HexaPresetHoldsToo) {
  EngineConfig c = IdealConfig();
  c.vehicles.push_back(HexaXParams());
  c.wind.mean_speed_m_s = 5.0;
  UavSpec hexa = Spec({0, 0, 10});
  hexa.vehicle = 1;
  Swarm s(c, {hexa}, 3);
  Fly(s, 10.0);
  double max_dev = 0.0;
  Fly(s, 30.0, [&] { max_dev = std::max(max_dev, Dist(s.Truth(0).position_m, {0, 0, 10})); });
  std::printf("hexa hover 5 m/s wind: max deviation %.4f m\n", max_dev);
  EXPECT_LT(max_dev, 1.0);
}

TEST(SwarmHover, HoldsWithinOneMetreInFiveMetrePerSecondWindWithTurbulence) {
  EngineConfig c = IdealConfig();
  c.wind.mean_speed_m_s = 5.0;
  c.wind.from_direction_rad = 0.7;
  Swarm s(c, {Spec({0, 0, 10})}, 7);
  double max_dev = 0.0;
  Fly(s, 10.0);  // wind switched on at t = 0: let the integrator settle first
  Fly(s, 60.0, [&] { max_dev = std::max(max_dev, Dist(s.Truth(0).position_m, {0, 0, 10})); });
  std::printf("hover 5 m/s wind + turbulence: max deviation %.4f m\n", max_dev);
  EXPECT_LT(max_dev, 1.0);
}

TEST(SwarmGoto, HundredMetresAtTenMetresPerSecond) {
  Swarm s(IdealConfig(), {Spec({0, 0, 20})}, 1);
  Fly(s, 2.0);
  s.DrainEvents();
  ASSERT_TRUE(s.ApplyCommand("test", 0, Goto({100, 0, 20}, 10.0, 42)).accepted);
  double max_speed = 0.0;
  std::int64_t done_ns = -1;
  Fly(s, 25.0, [&] {
    max_speed =
        std::max(max_speed, std::hypot(s.Truth(0).velocity_m_s.x(), s.Truth(0).velocity_m_s.y()));
    for (const auto& e : s.DrainEvents())
      if (e.type == EventType::kCommandCompleted && e.command_id == 42) done_ns = e.t_ns;
  });
  const double err = Dist(s.Truth(0).position_m, {100, 0, 20});
  std::printf(
      "goto 100 m @ 10 m/s: final error %.4f m, max speed %.4f m/s (overshoot %.2f %%), done at "
      "%.2f s\n",
      err, max_speed, 100.0 * (max_speed - 10.0) / 10.0, done_ns * 1e-9);
  EXPECT_GT(done_ns, 0);
  EXPECT_LT(err, 0.5);
  EXPECT_LT(max_speed, 10.5);
  EXPECT_GT(max_speed, 9.5);  // it did reach cruise speed
}

// Step response of one axis: 10-90 % rise time, overshoot, 2 % settling time.
struct StepResponse {
  double rise_s = -1, overshoot_m = 0, settle_s = -1;
};

StepResponse MeasureStep(Swarm& s, const Command& c, int axis, double from, double to,
                         double seconds) {
  EXPECT_TRUE(s.ApplyCommand("test", 0, c).accepted);
  const double t0 = s.TimeNs() * 1e-9;
  const double span = to - from, sign = span > 0 ? 1.0 : -1.0;
  double t10 = -1, t90 = -1, last_outside = t0;
  StepResponse r;
  Fly(s, seconds, [&] {
    const Vec3 p = s.Truth(0).position_m;
    const double x = axis == 0 ? p.x() : p.z();
    const double t = s.TimeNs() * 1e-9;
    const double frac = (x - from) / span;
    if (t10 < 0 && frac >= 0.1) t10 = t;
    if (t90 < 0 && frac >= 0.9) t90 = t;
    r.overshoot_m = std::max(r.overshoot_m, sign * (x - to));
    if (std::fabs(x - to) > 0.02 * std::fabs(span)) last_outside = t;
  });
  r.rise_s = t90 - t10;
  r.settle_s = last_outside - t0;
  return r;
}

TEST(SwarmGoto, HundredMetresInCrossAndHeadWindWithTurbulence) {
  for (const double from_rad :
       {1.5708, 4.7124}) {  // wind from the east (head wind), from the west (tail)
    EngineConfig c = IdealConfig();
    c.wind.mean_speed_m_s = 5.0;
    c.wind.from_direction_rad = from_rad;
    Swarm s(c, {Spec({0, 0, 20})}, 5);
    Fly(s, 10.0);
    ASSERT_TRUE(s.ApplyCommand("test", 0, Goto({100, 0, 20}, 10.0)).accepted);
    double max_speed = 0.0;
    Fly(s, 25.0, [&] {
      max_speed =
          std::max(max_speed, std::hypot(s.Truth(0).velocity_m_s.x(), s.Truth(0).velocity_m_s.y()));
    });
    const double err = Dist(s.Truth(0).position_m, {100, 0, 20});
    std::printf(
        "goto 100 m @ 10 m/s, 5 m/s wind from %.2f rad: final error %.3f m, max speed %.3f m/s\n",
        from_rad, err, max_speed);
    EXPECT_LT(err, 0.5);
    EXPECT_LT(max_speed, 10.5);
  }
}

// One step of the position controller from hover, and the bounds stated in
// docs/engine.md.
struct StepCase {
  const char* name;               // test name
  const char* label;              // printed before the measurements
  Vec3 start_m;                   // hover position [m]
  Vec3 goal_m;                    // go-to target [m]
  double speed_mps;               // go-to speed [m/s]
  int axis;                       // measured axis: 0 = x, 2 = z
  double rise_min_s, rise_max_s;  // the 10-90 % rise time lies in between [s]
  double overshoot_max_m;         // overshoot below this [m]
  double settle_max_s;            // 2 % settling time below this [s]
};

class SwarmStepResponse : public ::testing::TestWithParam<StepCase> {};

TEST_P(SwarmStepResponse, StaysWithinTheDocumentedBounds) {
  const StepCase& c = GetParam();
  Swarm s(IdealConfig(), {Spec(c.start_m)}, 1);
  Fly(s, 1.0);
  const StepResponse r = MeasureStep(s, Goto(c.goal_m, c.speed_mps), c.axis, c.start_m[c.axis],
                                     c.goal_m[c.axis], 15.0);
  std::printf("%s: rise %.3f s, overshoot %.4f m, settle(2%%) %.3f s\n", c.label, r.rise_s,
              r.overshoot_m, r.settle_s);
  EXPECT_GT(r.rise_s, c.rise_min_s);
  EXPECT_LT(r.rise_s, c.rise_max_s);
  EXPECT_LT(r.overshoot_m, c.overshoot_max_m);
  EXPECT_LT(r.settle_s, c.settle_max_s);
}

INSTANTIATE_TEST_SUITE_P(
    Steps, SwarmStepResponse,
    ::testing::Values(
        // Climb-rate limited: 4 m / 2.5 m/s = 1.6 s.
        StepCase{"AltitudeStepOfFiveMetres", "altitude step 10->15 m", Vec3(0, 0, 10),
                 Vec3(0, 0, 15), 15.0, 2, 1.5, 2.5, 0.1, 5.0},
        StepCase{"HorizontalStepOfTenMetresAtFiveMetresPerSecond", "position step 0->10 m @ 5 m/s",
                 Vec3(0, 0, 10), Vec3(10, 0, 10), 5.0, 0, 1.5, 3.0, 0.2, 6.0}),
    [](const ::testing::TestParamInfo<StepCase>& step) { return std::string(step.param.name); });

TEST(SwarmTakeoffLand, TakesOffLandsSoftlyAndDisarms) {
  Swarm s(IdealConfig(), {Spec({5, 5, 0})}, 1);
  EXPECT_TRUE(s.Truth(0).landed);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kArm, 1)).accepted);
  Command to = Cmd(CommandType::kTakeoff, 2);
  to.altitude_m = 12.0;
  ASSERT_TRUE(s.ApplyCommand("test", 0, to).accepted);
  std::vector<Event> ev = FlyCollect(s, 12.0);
  const Event* done = nullptr;
  for (const auto& e : ev)
    if (e.type == EventType::kCommandCompleted && e.command_id == 2) done = &e;
  ASSERT_NE(done, nullptr) << "take-off never completed";
  EXPECT_NEAR(s.Truth(0).position_m.z(), 12.0, 0.3);
  EXPECT_EQ(Count(ev, EventType::kCollision), 0);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kLand, 3)).accepted);
  ev = FlyCollect(s, 40.0);
  const Event* td = Find(ev, EventType::kTouchdown);
  ASSERT_NE(td, nullptr);
  std::printf("landing: touchdown speed %.4f m/s at t=%.2f s, final z %.4f m\n", td->speed_m_s,
              td->t_ns * 1e-9, s.Truth(0).position_m.z());
  EXPECT_LT(td->speed_m_s, 0.5);
  EXPECT_EQ(Count(ev, EventType::kCrash), 0);
  EXPECT_EQ(Count(ev, EventType::kCollision), 0);
  EXPECT_NE(Find(ev, EventType::kDisarmed), nullptr);
  bool land_done = false;
  for (const auto& e : ev) land_done |= e.type == EventType::kCommandCompleted && e.command_id == 3;
  EXPECT_TRUE(land_done);
  const UavState t = s.Truth(0);
  EXPECT_FALSE(t.armed);
  EXPECT_TRUE(t.landed);
  EXPECT_EQ(t.mode, FlightMode::kDisarmed);
  EXPECT_NEAR(t.position_m.z(), 0.25, 0.05);  // resting on its collision sphere
  EXPECT_NEAR(t.position_m.x(), 5.0, 0.3);
  EXPECT_EQ(Count(ev, EventType::kTouchdown), 1);
  // And again: re-arm, take off, no spurious ground collision.
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kArm, 4)).accepted);
  ASSERT_TRUE(s.ApplyCommand("test", 0, to).accepted);
  ev = FlyCollect(s, 10.0);
  EXPECT_NEAR(s.Truth(0).position_m.z(), 12.0, 0.3);
  EXPECT_EQ(Count(ev, EventType::kCollision), 0);
}

TEST(SwarmCommands, NonOwnerIsRejectedAndCounted) {
  Swarm s(IdealConfig(), {Spec({0, 0, 0}, "takeoff")}, 1);
  const CommandResult r = s.ApplyCommand("muscop", 0, Cmd(CommandType::kArm, 9));
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.reason, RejectReason::kNotOwner);
  EXPECT_EQ(r.message, "module 'muscop' does not own uav 0 (owner 'takeoff')");
  EXPECT_EQ(s.Metrics(0).rejected_not_owner, 1);
  const auto ev = s.DrainEvents();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].type, EventType::kCommandRejected);
  EXPECT_EQ(ev[0].command_id, 9u);
  EXPECT_FALSE(s.Truth(0).armed);
  s.SetOwner(0, "muscop");
  EXPECT_TRUE(s.ApplyCommand("muscop", 0, Cmd(CommandType::kArm, 10)).accepted);
  EXPECT_FALSE(s.ApplyCommand("takeoff", 0, Cmd(CommandType::kDisarm, 11)).accepted);
  EXPECT_EQ(s.Metrics(0).rejected_not_owner, 2);
}

TEST(SwarmCommands, InvalidRequestsAreRejectedWithReasons) {
  Swarm s(IdealConfig(), {Spec({0, 0, 0})}, 1);
  EXPECT_EQ(s.ApplyCommand("test", 0, Goto({1, 0, 5}, 5)).reason, RejectReason::kNotArmed);
  Command to = Cmd(CommandType::kTakeoff);
  to.altitude_m = 5;
  EXPECT_EQ(s.ApplyCommand("test", 0, to).reason, RejectReason::kNotArmed);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kArm)).accepted);
  EXPECT_EQ(s.ApplyCommand("test", 0, Goto({1, 0, 5}, 5)).reason, RejectReason::kNotAirborne);
  ASSERT_TRUE(s.ApplyCommand("test", 0, to).accepted);
  Fly(s, 1.0);
  const CommandResult fast = s.ApplyCommand("test", 0, Goto({100, 0, 5}, 20));
  EXPECT_EQ(fast.reason, RejectReason::kInvalidArgument);
  EXPECT_EQ(fast.message, "goto: speed_m_s 20; allowed (0, 15]");
  EXPECT_EQ(s.ApplyCommand("test", 0, Cmd(CommandType::kDisarm)).reason, RejectReason::kAirborne);
  EXPECT_EQ(s.ApplyCommand("test", 7, Cmd(CommandType::kHold)).reason, RejectReason::kNoSuchUav);
  EXPECT_EQ(s.Metrics(0).rejected_other, 5);
  // A new command supersedes the take-off: aborted event.
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kHold, 77)).accepted);
  EXPECT_NE(Find(s.DrainEvents(), EventType::kCommandAborted), nullptr);
}

TEST(SwarmWorld, FlyingIntoABuildingIsACollisionAndACrash) {
  EngineConfig c = IdealConfig();
  Building b;
  b.footprint_m = {{20, -10}, {30, -10}, {30, 10}, {20, 10}};
  b.height_m = 30;
  c.world.buildings = {b};
  Swarm s(c, {Spec({0, 0, 10})}, 1);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Goto({50, 0, 10}, 8.0)).accepted);
  std::vector<Event> ev = FlyCollect(s, 10.0);
  const Event* col = Find(ev, EventType::kCollision);
  ASSERT_NE(col, nullptr);
  EXPECT_EQ(col->obstacle, ObstacleKind::kBuilding);
  EXPECT_EQ(col->obstacle_index, 0);
  EXPECT_NEAR(col->position_m.x(), 20.0 - 0.25, 0.2);
  std::printf("building impact at %.2f m/s\n", col->speed_m_s);
  EXPECT_NE(Find(ev, EventType::kCrash), nullptr);
  EXPECT_LT(s.Truth(0).position_m.x(), 20.0);  // did not pass through
  EXPECT_EQ(s.Metrics(0).collisions, 1 + 0 * Count(ev, EventType::kCollision));
  EXPECT_TRUE(s.Metrics(0).failed);
}

TEST(SwarmWorld, HeadOnUavsCollideAndNearMissesAreCounted) {
  Swarm s(IdealConfig(),
          {Spec({0, 0, 10}), Spec({30, 0, 10}), Spec({0, 20, 10}), Spec({30, 23, 10})}, 1);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Goto({30, 0, 10}, 4.0)).accepted);
  ASSERT_TRUE(s.ApplyCommand("test", 1, Goto({0, 0, 10}, 4.0)).accepted);
  ASSERT_TRUE(
      s.ApplyCommand("test", 2, Goto({30, 20, 10}, 4.0)).accepted);  // passes 3 m from uav 3's path
  ASSERT_TRUE(s.ApplyCommand("test", 3, Goto({0, 23, 10}, 4.0)).accepted);
  std::vector<Event> ev = FlyCollect(s, 12.0);
  int uav_collisions = 0;
  for (const auto& e : ev)
    if (e.type == EventType::kCollision && e.obstacle == ObstacleKind::kUav) {
      ++uav_collisions;
      EXPECT_TRUE((e.uav == 0 && e.other_uav == 1) || (e.uav == 1 && e.other_uav == 0));
    }
  EXPECT_EQ(uav_collisions, 2);
  EXPECT_EQ(s.Totals().uav_collisions, 1);  // one pair, one contact
  EXPECT_GE(s.Metrics(2).near_misses, 1);
  EXPECT_NEAR(s.Metrics(2).min_separation_m, 3.0, 0.2);
  EXPECT_EQ(s.Metrics(2).collisions, 0);
  EXPECT_LT(s.MinSeparationM(), 1.0);
  EXPECT_EQ(s.Totals().min_separation_m, s.MinSeparationM());
}

TEST(SwarmWorld, OneClosePassOfTwoUavsIsOneNearMiss) {
  // Opposite courses 3 m apart: the two UAVs pass each other once, closer than 5 m.
  Swarm s(IdealConfig(), {Spec({0, 0, 10}), Spec({30, 3, 10})}, 1);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Goto({30, 0, 10}, 4.0)).accepted);
  ASSERT_TRUE(s.ApplyCommand("test", 1, Goto({0, 3, 10}, 4.0)).accepted);
  std::vector<Event> ev = FlyCollect(s, 12.0);
  EXPECT_EQ(Count(ev, EventType::kNearMiss), 1);
  EXPECT_EQ(s.Totals().near_misses, 1);  // the pair, once
  EXPECT_EQ(s.Metrics(0).near_misses, 1);
  EXPECT_EQ(s.Metrics(1).near_misses, 1);
  EXPECT_EQ(s.Totals().uav_collisions, 0);
  EXPECT_NEAR(s.Totals().min_separation_m, 3.0, 0.2);
}

TEST(SwarmWorld, TakesOffFromAndLandsOnDemTerrain) {
  EngineConfig c = IdealConfig();
  c.world.dem = SampledDem(41, 41, -100, -100, 5, [](double x, double y) {
    return 20.0 + 0.1 * x + 0.05 * y;
  });                                  // a hillside
  Swarm s(c, {Spec({-50, 0, 0})}, 1);  // z below the ground: placed on it
  EXPECT_NEAR(s.Truth(0).position_m.z(), s.TerrainHeightM(-50, 0) + 0.25, 1e-9);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kArm)).accepted);
  Command to = Cmd(CommandType::kTakeoff, 2);
  to.altitude_m = 10;
  ASSERT_TRUE(s.ApplyCommand("test", 0, to).accepted);
  Fly(s, 8.0);
  EXPECT_NEAR(s.Truth(0).position_m.z(), s.TerrainHeightM(-50, 0) + 10.0,
              0.3);  // above the ground, not the origin
  ASSERT_TRUE(
      s.ApplyCommand("test", 0, Goto({50, 0, 35}, 8.0, 3)).accepted);  // terrain there is 25 m
  Fly(s, 20.0);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kLand, 4)).accepted);
  std::vector<Event> ev = FlyCollect(s, 30.0);
  const Event* td = Find(ev, EventType::kTouchdown);
  ASSERT_NE(td, nullptr);
  EXPECT_EQ(td->obstacle, ObstacleKind::kTerrain);
  EXPECT_LT(td->speed_m_s, 0.5);
  EXPECT_TRUE(s.Truth(0).landed);
  EXPECT_NEAR(s.Truth(0).position_m.z() - s.TerrainHeightM(s.Truth(0).position_m.x(), 0), 0.25,
              0.05);
}

TEST(SwarmWorld, LandingOnARoofIsATouchdownNotACollision) {
  EngineConfig c = IdealConfig();
  Building b;
  b.footprint_m = {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  b.height_m = 15;
  c.world.buildings = {b};
  Swarm s(c, {Spec({0, 0, 25})}, 1);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kLand)).accepted);
  std::vector<Event> ev = FlyCollect(s, 40.0);
  const Event* td = Find(ev, EventType::kTouchdown);
  ASSERT_NE(td, nullptr);
  EXPECT_EQ(td->obstacle, ObstacleKind::kBuilding);
  EXPECT_LT(td->speed_m_s, 0.5);  // the slow final descent starts 10 m above the roof
  EXPECT_EQ(Count(ev, EventType::kCollision), 0);
  EXPECT_NEAR(s.Truth(0).position_m.z(), 15.25, 0.05);
  EXPECT_FALSE(s.Truth(0).armed);
  // Take off again from the roof: the altitude is above the roof.
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kArm, 7)).accepted);
  Command to = Cmd(CommandType::kTakeoff, 8);
  to.altitude_m = 5.0;
  ASSERT_TRUE(s.ApplyCommand("test", 0, to).accepted);
  Fly(s, 8.0);
  EXPECT_NEAR(s.Truth(0).position_m.z(), 20.0, 0.3);
}

TEST(SwarmWorld, UavsCanStartOnARoof) {
  EngineConfig c = IdealConfig();
  Building b;
  b.footprint_m = {{0, 0}, {10, 0}, {10, 10}, {5, 10}, {5, 5}, {0, 5}};  // L-shaped
  b.height_m = 12;
  c.world.buildings = {b};
  Swarm s(c, {Spec({2, 2, 12}), Spec({2, 8, 12})}, 1);  // (2, 8) is outside the L: in the air
  EXPECT_TRUE(s.Truth(0).landed);
  EXPECT_NEAR(s.Truth(0).position_m.z(), 12.25, 1e-9);
  EXPECT_FALSE(s.Truth(1).landed);
  Fly(s, 2.0);
  EXPECT_NEAR(s.Truth(0).position_m.z(), 12.25, 0.01);
  EXPECT_NEAR(s.Truth(1).position_m.z(), 12.0, 0.05);  // hovering where it was put
}

TEST(SwarmSensors, EstimateErrorsHaveTheConfiguredSigma) {
  EngineConfig c;  // defaults: GNSS 1.5 m horizontal, 3 m vertical, baro 0.5 m
  std::vector<UavSpec> specs;
  for (int i = 0; i < 400; ++i) specs.push_back(Spec({10.0 * (i % 20), 10.0 * (i / 20), 0}));
  Swarm s(c, specs, 99);
  Fly(s, 1.0);
  double ex = 0, ez = 0, eb = 0;
  for (int i = 0; i < 400; ++i) {
    const UavState t = s.Truth(i), e = s.Estimate(i);
    ex += (e.position_m.x() - t.position_m.x()) * (e.position_m.x() - t.position_m.x());
    eb += (e.position_m.z() - t.position_m.z()) * (e.position_m.z() - t.position_m.z());
    ez += (e.gnss_altitude_m - t.position_m.z()) * (e.gnss_altitude_m - t.position_m.z());
  }
  const double sx = std::sqrt(ex / 400), sb = std::sqrt(eb / 400), sz = std::sqrt(ez / 400);
  std::printf("estimate error std over 400 UAVs: x %.3f m, baro %.3f m, gnss z %.3f m\n", sx, sb,
              sz);
  EXPECT_NEAR(sx, 1.5, 0.15);
  EXPECT_NEAR(sb, 0.5, 0.05);
  EXPECT_NEAR(sz, 3.0, 0.3);
}

TEST(SwarmCommands, YawSetPointIsReachedWithoutLosingPosition) {
  Swarm s(IdealConfig(), {Spec({0, 0, 10})}, 1);
  Command h = Cmd(CommandType::kHold, 1);
  h.yaw_rad = 1.5707963;
  ASSERT_TRUE(s.ApplyCommand("test", 0, h).accepted);
  double max_dev = 0;
  Fly(s, 5.0, [&] { max_dev = std::max(max_dev, Dist(s.Truth(0).position_m, {0, 0, 10})); });
  EXPECT_NEAR(YawOf(s.Truth(0).attitude), 1.5707963, 0.02);
  Command g = Goto({0, 20, 10}, 5.0, 2);
  g.yaw_rad = -3.0;  // almost a half turn, the short way through +-pi
  ASSERT_TRUE(s.ApplyCommand("test", 0, g).accepted);
  Fly(s, 12.0);
  EXPECT_NEAR(YawOf(s.Truth(0).attitude), -3.0, 0.02);
  EXPECT_LT(Dist(s.Truth(0).position_m, {0, 20, 10}), 0.3);
  std::printf("yaw 90 deg in hold: max position deviation %.4f m\n", max_dev);
  EXPECT_LT(max_dev, 0.3);
}

TEST(SwarmCommands, VelocitySetPointIsTrackedAndHoldBrakes) {
  Swarm s(IdealConfig(), {Spec({0, 0, 10})}, 1);
  Command v = Cmd(CommandType::kVelocity, 1);
  v.velocity_m_s = Vec3(3.0, -2.0, 1.0);
  ASSERT_TRUE(s.ApplyCommand("test", 0, v).accepted);
  Fly(s, 8.0);
  const Vec3 vel = s.Truth(0).velocity_m_s;
  std::printf("velocity set-point (3,-2,1): flown (%.3f, %.3f, %.3f) m/s\n", vel.x(), vel.y(),
              vel.z());
  EXPECT_NEAR(vel.x(), 3.0, 0.1);
  EXPECT_NEAR(vel.y(), -2.0, 0.1);
  EXPECT_NEAR(vel.z(), 1.0, 0.1);
  v.velocity_m_s = Vec3(0, 0, 3.0);  // above the 2.5 m/s climb limit
  EXPECT_EQ(s.ApplyCommand("test", 0, v).reason, RejectReason::kInvalidArgument);
  const Vec3 p0 = s.Truth(0).position_m;
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kHold, 2)).accepted);
  Fly(s, 10.0);
  // Braking at 2.5 m/s^2 from 3.6 m/s horizontally takes ~2.6 m.
  const Vec3 p1 = s.Truth(0).position_m;
  const double stop = std::hypot(p1.x() - p0.x(), p1.y() - p0.y());
  std::printf("hold from 3.6 m/s: stopped after %.3f m, speed %.4f m/s\n", stop,
              s.Truth(0).velocity_m_s.norm());
  EXPECT_LT(s.Truth(0).velocity_m_s.norm(), 0.05);
  EXPECT_GT(stop, 2.0);
  EXPECT_LT(stop, 4.0);
}

TEST(SwarmScale, HundredUavsTakeOffAndLandWithoutCollisions) {
  std::vector<UavSpec> specs;
  for (int i = 0; i < 100; ++i) specs.push_back(Spec({10.0 * (i % 10), 10.0 * (i / 10), 0}));
  Swarm s(IdealConfig(), specs, 11);
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(s.ApplyCommand("test", i, Cmd(CommandType::kArm)).accepted);
    Command to = Cmd(CommandType::kTakeoff, 2);
    to.altitude_m = 10.0 + 0.1 * i;
    ASSERT_TRUE(s.ApplyCommand("test", i, to).accepted);
  }
  std::vector<Event> ev = FlyCollect(s, 10.0);
  for (int i = 0; i < 100; ++i)
    ASSERT_TRUE(s.ApplyCommand("test", i, Cmd(CommandType::kLand, 3)).accepted);
  FlyCollect(s, 40.0, ev);
  EXPECT_EQ(Count(ev, EventType::kTouchdown), 100);
  EXPECT_EQ(Count(ev, EventType::kCollision), 0);
  EXPECT_EQ(Count(ev, EventType::kNearMiss), 0);  // 10 m apart
  for (int i = 0; i < 100; ++i) {
    EXPECT_TRUE(s.Truth(i).landed) << i;
    EXPECT_FALSE(s.Truth(i).armed) << i;
    EXPECT_GT(s.Metrics(i).energy_wh, 0.5) << i;
    EXPECT_NEAR(s.Metrics(i).distance_flown_m, 2 * (10.0 + 0.1 * i - 0.25), 0.5) << i;
  }
}

TEST(SwarmSensors, WithDefaultGnssNoiseAndWindTheMissionStillFliesWithinBounds) {
  EngineConfig c;  // default GNSS / baro / velocity errors
  c.wind.mean_speed_m_s = 5.0;
  Swarm s(c, {Spec({0, 0, 0})}, 21);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kArm)).accepted);
  Command to = Cmd(CommandType::kTakeoff, 2);
  to.altitude_m = 20;
  ASSERT_TRUE(s.ApplyCommand("test", 0, to).accepted);
  Fly(s, 12.0);
  ASSERT_TRUE(s.ApplyCommand("test", 0, Goto({100, 0, 20}, 10.0, 3)).accepted);
  double max_speed = 0;
  Fly(s, 25.0, [&] {
    max_speed =
        std::max(max_speed, std::hypot(s.Truth(0).velocity_m_s.x(), s.Truth(0).velocity_m_s.y()));
  });
  const double est_err = Dist(s.Estimate(0).position_m, {100, 0, 20});
  const double truth_err = Dist(s.Truth(0).position_m, {100, 0, 20});
  ASSERT_TRUE(s.ApplyCommand("test", 0, Cmd(CommandType::kLand, 4)).accepted);
  std::vector<Event> ev = FlyCollect(s, 60.0);
  const Event* td = Find(ev, EventType::kTouchdown);
  ASSERT_NE(td, nullptr);
  std::printf(
      "default noise + 5 m/s wind: goto estimate error %.3f m, truth error %.3f m (GNSS error), "
      "max speed %.3f m/s, "
      "touchdown %.3f m/s\n",
      est_err, truth_err, max_speed, td->speed_m_s);
  EXPECT_LT(est_err, 0.5);        // where the autopilot believes it is
  EXPECT_LT(truth_err, 4 * 1.5);  // the truth is off by the GNSS error (sigma 1.5 m per axis)
  EXPECT_LT(max_speed, 10.5);
  EXPECT_LT(td->speed_m_s, 0.5);
  EXPECT_FALSE(s.Truth(0).armed);
}

}  // namespace
}  // namespace swarmsim::engine
