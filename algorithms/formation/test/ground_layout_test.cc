#include "swarmsim/formation/ground_layout.h"

#include <gtest/gtest.h>

namespace swarmsim::formation {
namespace {

TEST(GroundLayout, TwoClustersOfDifferentSizes) {
  const auto v = MakeTwoClusters(
      {.large_count = 20, .small_count = 5, .min_distance_m = 50, .separation_m = 800});
  ASSERT_EQ(v.size(), 25u);
  // Large cluster on the −x side, small on the +x side, centres ±400 m.
  std::vector<Vec3> large(v.begin(), v.begin() + 20);
  std::vector<Vec3> small(v.begin() + 20, v.end());
  EXPECT_NEAR(large[0].x(), -400, 1e-9);
  EXPECT_NEAR(small[0].x(), 400, 1e-9);
  for (const Vec3& p : large) EXPECT_LT(p.x(), -200);
  for (const Vec3& p : small) EXPECT_GT(p.x(), 200);
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (std::size_t j = i + 1; j < v.size(); ++j) EXPECT_GE((v[i] - v[j]).norm(), 50 - 1e-9);
  }
}

TEST(GroundLayout, OverlappingClustersAreRefused) {
  EXPECT_THROW(
      MakeTwoClusters(
          {.large_count = 20, .small_count = 5, .min_distance_m = 50, .separation_m = 100}),
      std::invalid_argument);
}

TEST(GroundLayout, ShiftedTighterAir) {
  const auto ground = MakeFormation(
      {.shape = Shape::kLinear, .count = 25, .min_distance_m = 50, .centre = {10, 20, 0}});
  const auto air = MakeShiftedAir(
      ground, {.shape = Shape::kMatrix, .count = 25, .min_distance_m = 10, .altitude_m = 30},
      {50, 0, 0});
  ASSERT_EQ(air.size(), 25u);
  EXPECT_NEAR(air[0].x(), 60, 1e-9);
  EXPECT_NEAR(air[0].y(), 20, 1e-9);
  EXPECT_EQ(air[0].z(), 30);
}

TEST(GroundLayout, RandomGroundSpacingAndCentroid) {
  const auto g = MakeRandomGround(200, 10, {0, 0, 0}, 5);
  ASSERT_EQ(g.size(), 200u);
  for (std::size_t i = 0; i < g.size(); ++i) {
    for (std::size_t j = i + 1; j < g.size(); ++j) EXPECT_GE((g[i] - g[j]).norm(), 10.0);
  }
  const Vec3 c = Centroid(g);
  EXPECT_LT(std::abs(c.x()), 30);
  EXPECT_LT(std::abs(c.y()), 30);
}

}  // namespace
}  // namespace swarmsim::formation
