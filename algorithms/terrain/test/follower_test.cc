#include "swarmsim/terrain/follower.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "swarmsim/engine/swarm.h"

namespace swarmsim::terrain {
namespace {

using engine::Command;
using engine::CommandType;

// A flat DEM at `height_m`, 200 m square around the origin, 2 m cells.
DemGrid Flat(double height_m) {
  DemGrid g;
  g.ncols = g.nrows = 101;
  g.xll_m = g.yll_m = -100;
  g.cell_size_m = 2;
  g.heights_m.assign(101 * 101, height_m);
  return g;
}

// A DEM rising to the east with `slope` (dz/dx), 2 m cells, x in [-100, 300].
DemGrid Ramp(double slope) {
  DemGrid g;
  g.ncols = 201;
  g.nrows = 11;
  g.xll_m = -100;
  g.yll_m = -10;
  g.cell_size_m = 2;
  for (int r = 0; r < g.nrows; ++r)
    for (int c = 0; c < g.ncols; ++c) g.heights_m.push_back(slope * (g.xll_m + 2.0 * c));
  return g;
}

TEST(Follower, PdLawIsEquation76WithTheVerticalLimit) {
  const FollowParams p;  // Kp 1.5, Kd 1.9, Ts 0.2 s, 5 m/s
  FollowState s;
  EXPECT_DOUBLE_EQ(VerticalSpeed(p, 2.0, s), 3.0);               // first update: no derivative kick
  EXPECT_DOUBLE_EQ(VerticalSpeed(p, 1.8, s), 1.5 * 1.8 - 1.9);   // e falls 0.2 m in 0.2 s
  EXPECT_DOUBLE_EQ(VerticalSpeed(p, 10.0, s), 5.0);              // clamped
  EXPECT_DOUBLE_EQ(VerticalSpeed(p, -10.0, s), -5.0);
}

TEST(Follower, ReferenceIsTheGroundAtTheLookAheadPointPlusTheWantedHeight) {
  FollowParams p;
  p.look_ahead_m = 8;
  FollowState s;
  const FollowStep step = FollowUpdate(p, Ramp(0.1), {0, 0, 20.5}, {100, 0}, 20, s);
  EXPECT_NEAR(step.reference_m, 0.1 * 8 + 20, 1e-12);  // 8 m ahead, 0.8 m higher
  EXPECT_NEAR(step.error_m, 0.3, 1e-12);
  EXPECT_FALSE(step.horizontal_stopped);
  EXPECT_NEAR(step.velocity_mps[0], 15.0, 1e-12);  // eq. 7.7: max_v_hor along û
  EXPECT_NEAR(step.velocity_mps[1], 0.0, 1e-12);
  EXPECT_NEAR(step.velocity_mps[2], 1.5 * 0.3, 1e-12);
}

TEST(Follower, HorizontalSpeedDropsToZeroWhileTheVerticalSpeedIsAbove90PercentOfItsMaximum) {
  const FollowParams p;
  FollowState s;
  // 3.1 m low: v_z = 4.65 m/s > 4.5 m/s -> hold horizontally.
  FollowStep step = FollowUpdate(p, Flat(0), {0, 0, 16.9}, {100, 0}, 20, s);
  EXPECT_NEAR(step.velocity_mps[2], 4.65, 1e-12);
  EXPECT_TRUE(step.horizontal_stopped);
  EXPECT_EQ(step.velocity_mps[0], 0.0);
  // 2.9 m low (e constant, no derivative): 4.35 m/s <= 4.5 m/s -> fly on.
  FollowState s2;
  step = FollowUpdate(p, Flat(0), {0, 0, 17.1}, {100, 0}, 20, s2);
  EXPECT_FALSE(step.horizontal_stopped);
  EXPECT_NEAR(step.velocity_mps[0], 15.0, 1e-12);
}

TEST(Follower, SlowsDownToStopAtTheWaypoint) {
  const FollowParams p;
  FollowState s;
  const FollowStep step = FollowUpdate(p, Flat(0), {0, 0, 20}, {0, 5}, 20, s);
  EXPECT_NEAR(step.velocity_mps[1], std::sqrt(2 * 2.5 * 5), 1e-12);  // sqrt(2 a d) < 15 m/s
  FollowState s2;
  const FollowStep at = FollowUpdate(p, Flat(0), {0, 5, 20}, {0, 5}, 20, s2);
  EXPECT_EQ(at.velocity_mps[0], 0.0);
  EXPECT_EQ(at.velocity_mps[1], 0.0);
}

// The thesis's tuning experiment (§7.3.1, Fig. 7.12) on the real engine: a UAV holds
// 20 m, the reference steps to 30 m, the PD drives the autopilot's velocity mode every
// 200 ms on the UAV's own estimate. Returns the peak altitude and the altitude after 30 s.
struct StepResponse {
  double peak_m = 0;
  double final_m = 0;
  double rise_s = -1;  // first time within 10 % of the step
};

StepResponse RunStep(const FollowParams& p) {
  engine::EngineConfig config;
  config.sensors.gnss_sigma_horizontal_m = config.sensors.gnss_sigma_vertical_m = 0;
  config.sensors.baro_sigma_m = config.sensors.velocity_sigma_m_s = 0;
  config.autopilot.max_climb_rate_m_s = p.max_vertical_mps;
  config.autopilot.max_descent_rate_m_s = p.max_vertical_mps;
  engine::UavSpec spec;
  spec.owner = "terrain";
  engine::Swarm swarm(config, {spec}, 1);
  Command c;
  c.type = CommandType::kArm;
  swarm.ApplyCommand("terrain", 0, c);
  c.type = CommandType::kTakeoff;
  c.altitude_m = 20;
  swarm.ApplyCommand("terrain", 0, c);
  std::int64_t t = 0;
  const std::int64_t period = std::llround(p.period_s * 1e9);
  while (t < 40'000'000'000) swarm.Step(t += period);  // climbed and settled at 20 m
  const double z0 = swarm.Estimate(0).position_m.z, step_m = 10.0;
  FollowState s;
  StepResponse r;
  r.peak_m = z0;
  for (int k = 0; k < 150; ++k) {  // 30 s
    const double z = swarm.Estimate(0).position_m.z;
    Command v;
    v.type = CommandType::kVelocity;
    v.velocity_m_s = {0, 0, VerticalSpeed(p, z0 + step_m - z, s)};
    swarm.ApplyCommand("terrain", 0, v);
    swarm.Step(t += period);
    const double z_now = swarm.Truth(0).position_m.z;
    r.peak_m = std::max(r.peak_m, z_now);
    if (r.rise_s < 0 && z_now >= z0 + 0.9 * step_m) r.rise_s = (k + 1) * p.period_s;
  }
  r.final_m = swarm.Truth(0).position_m.z - z0;
  r.peak_m -= z0;
  return r;
}

TEST(Follower, TunedPdStepResponseSettlesWithLessThan20PercentOvershoot) {
  const StepResponse r = RunStep(FollowParams{});
  RecordProperty("overshoot_percent", std::to_string((r.peak_m / 10.0 - 1) * 100));
  RecordProperty("rise_s", std::to_string(r.rise_s));
  EXPECT_LT(r.peak_m, 10.0 * 1.2) << "overshoot " << (r.peak_m / 10.0 - 1) * 100 << " %";
  EXPECT_NEAR(r.final_m, 10.0, 0.5);
  EXPECT_GT(r.rise_s, 0.0);
  EXPECT_LT(r.rise_s, 6.0);
}

TEST(Follower, LowProportionalGainRisesWithoutOvershootButSlowly) {
  FollowParams p;
  p.kp = 0.5;  // thesis Fig. 7.11a: "at 0.5 the UAV reaches the new altitude without any overshoot"
  p.kd = 0.0;
  const StepResponse slow = RunStep(p);
  const StepResponse tuned = RunStep(FollowParams{});
  EXPECT_LT(slow.peak_m, 10.0 * 1.02);
  EXPECT_GT(slow.rise_s, tuned.rise_s);
}

}  // namespace
}  // namespace swarmsim::terrain
