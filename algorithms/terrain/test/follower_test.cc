#include "swarmsim/terrain/follower.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace swarmsim::terrain {
namespace {

// A flat DEM at `height_m`, 200 m square around the origin, 2 m cells.
world::DemGrid Flat(double height_m) {
  world::DemGrid g;
  g.ncols = g.nrows = 101;
  g.xll_m = g.yll_m = -100;
  g.cell_size_m = 2;
  g.heights_m.assign(101 * 101, height_m);
  return g;
}

// A DEM rising to the east with `slope` (dz/dx), 2 m cells, x in [-100, 300].
world::DemGrid Ramp(double slope) {
  world::DemGrid g;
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
  EXPECT_DOUBLE_EQ(VerticalSpeed(p, 2.0, s), 3.0);              // first update: no derivative kick
  EXPECT_DOUBLE_EQ(VerticalSpeed(p, 1.8, s), 1.5 * 1.8 - 1.9);  // e falls 0.2 m in 0.2 s
  EXPECT_DOUBLE_EQ(VerticalSpeed(p, 10.0, s), 5.0);             // clamped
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

}  // namespace
}  // namespace swarmsim::terrain
