#include "swarmsim/geometry/close_pairs.h"

#include <gtest/gtest.h>

#include "swarmsim/core/random.h"
#include "swarmsim/geometry/planning_streams.h"

namespace swarmsim::geometry {
namespace {

// Random 3-segment climb paths: vertical, diagonal, vertical.
std::vector<Vec3> RandomPaths(int n, std::uint64_t seed, double half) {
  RandomStream rng(seed, StreamComponent::kPlanning, PlanningPurpose::kInstances);
  std::vector<Vec3> v;
  for (int k = 0; k < n; ++k) {
    const Vec3 g{rng.Uniform(-half, half), rng.Uniform(-half, half), 0};
    const Vec3 a{rng.Uniform(-half, half), rng.Uniform(-half, half), 30};
    v.push_back(g);
    v.push_back({g.x(), g.y(), 10});
    v.push_back({a.x(), a.y(), 20});
    v.push_back(a);
  }
  return v;
}

TEST(ClosePathPairs, EqualsNaiveOnRandomPaths) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<Vec3> v = RandomPaths(300, seed, 200);
    const auto fast = ClosePathPairs(v, 4, 8.0);
    const auto naive = ClosePathPairsNaive(v, 4, 8.0);
    ASSERT_EQ(fast.size(), naive.size()) << "seed " << seed;
    ASSERT_FALSE(naive.empty());
    for (std::size_t i = 0; i < fast.size(); ++i) {
      EXPECT_EQ(fast[i].a, naive[i].a);
      EXPECT_EQ(fast[i].b, naive[i].b);
      EXPECT_DOUBLE_EQ(fast[i].distance_m, naive[i].distance_m);
    }
  }
}

TEST(ClosePathPairs, StraightSegments) {
  // Two crossing straight paths 2 m apart vertically and one far away.
  const std::vector<Vec3> v{{0, 0, 0},    {10, 0, 10}, {0, 10, 2},
                            {10, -10, 2}, {100, 0, 0}, {100, 0, 30}};
  const auto pairs = ClosePathPairs(v, 2, 5.0);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].a, 0);
  EXPECT_EQ(pairs[0].b, 1);
  EXPECT_LT(pairs[0].distance_m, 5.0);
}

}  // namespace
}  // namespace swarmsim::geometry
