// Spatial-grid close-pair search against brute force.
#include "proximity.h"

#include <gtest/gtest.h>

#include <cmath>

#include "swarmsim/core/random.h"

namespace swarmsim::engine {
namespace {

TEST(ProximityGrid, FindsExactlyThePairsBruteForceFinds) {
  RandomStream rng(5);
  std::vector<Vec3> pts;
  std::vector<std::uint8_t> active;
  for (int i = 0; i < 1500; ++i) {
    pts.push_back({200 * rng.Uniform() - 100, 200 * rng.Uniform() - 100, 30 * rng.Uniform()});
    active.push_back(i % 7 != 0);
  }
  ProximityGrid grid;
  std::vector<ClosePair> got;
  grid.FindPairs(pts, active, 5.0, got);
  std::vector<ClosePair> want;
  for (int i = 0; i < 1500; ++i)
    for (int j = i + 1; j < 1500; ++j) {
      if (!active[i] || !active[j]) continue;
      const double r = (pts[j] - pts[i]).norm();
      if (r < 5.0) want.push_back({i, j, r});
    }
  ASSERT_GT(want.size(), 100u);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(got[k].a, want[k].a);
    EXPECT_EQ(got[k].b, want[k].b);
    EXPECT_DOUBLE_EQ(got[k].distance_m, want[k].distance_m);
  }
}

}  // namespace
}  // namespace swarmsim::engine
