#include "swarmsim/formation/formation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace swarmsim::formation {
namespace {

void ExpectAt(const Vec3& p, double x, double y, double z) {
  EXPECT_NEAR(p.x(), x, 1e-9);
  EXPECT_NEAR(p.y(), y, 1e-9);
  EXPECT_NEAR(p.z(), z, 1e-9);
}

double MinSpacing(const std::vector<Vec3>& v) {
  double best = 1e300;
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (std::size_t j = i + 1; j < v.size(); ++j) best = std::min(best, (v[i] - v[j]).norm());
  }
  return best;
}

TEST(Formation, LinearIsArduSimOrder) {
  const auto v = MakeFormation({.shape = Shape::kLinear,
                                .count = 5,
                                .min_distance_m = 10,
                                .centre = {100, 200, 0},
                                .altitude_m = 30});
  ASSERT_EQ(v.size(), 5u);
  ExpectAt(v[0], 100, 200, 30);
  ExpectAt(v[1], 90, 200, 30);
  ExpectAt(v[2], 110, 200, 30);
  ExpectAt(v[3], 80, 200, 30);
  ExpectAt(v[4], 120, 200, 30);
}

TEST(Formation, LinearHeadingRotatesTheAxis) {
  const auto v = MakeFormation({.shape = Shape::kLinear,
                                .count = 3,
                                .min_distance_m = 10,
                                .heading_rad = std::numbers::pi / 2});
  ExpectAt(v[1], 0, -10, 0);
  ExpectAt(v[2], 0, 10, 0);
}

TEST(Formation, CircleOfFiveHasRingRadiusD) {
  const auto v = MakeFormation({.shape = Shape::kCircle, .count = 5, .min_distance_m = 10});
  ASSERT_EQ(v.size(), 5u);
  ExpectAt(v[0], 0, 0, 0);
  ExpectAt(v[1], 10, 0, 0);
  ExpectAt(v[2], 0, 10, 0);
  ExpectAt(v[3], -10, 0, 0);
  ExpectAt(v[4], 0, -10, 0);
}

TEST(Formation, CircleOfNineGrowsTheRing) {
  const auto v = MakeFormation({.shape = Shape::kCircle, .count = 9, .min_distance_m = 10});
  ASSERT_EQ(v.size(), 9u);
  // r = d / (2·sin(π/8)) = 13.0656… m, angles (i − 1)·45° from +x.
  const double r = 10.0 / (2.0 * std::sin(std::numbers::pi / 8));
  EXPECT_NEAR(r, 13.065629648763766, 1e-12);
  ExpectAt(v[0], 0, 0, 0);
  for (int i = 1; i < 9; ++i) {
    const double a = (i - 1) * std::numbers::pi / 4;
    ExpectAt(v[i], r * std::cos(a), r * std::sin(a), 0);
  }
  // Neighbours on the ring are exactly d apart.
  EXPECT_NEAR((v[1] - v[2]).norm(), 10.0, 1e-9);
}

TEST(Formation, MatrixFillsFromTheCentre) {
  const auto v = MakeFormation({.shape = Shape::kMatrix, .count = 10, .min_distance_m = 5});
  const double expect[10][2] = {{0, 0}, {5, 0},  {0, 5},   {-5, 0}, {0, -5},
                                {5, 5}, {-5, 5}, {-5, -5}, {5, -5}, {10, 0}};
  for (int i = 0; i < 10; ++i) ExpectAt(v[i], expect[i][0], expect[i][1], 0);
}

TEST(Formation, MeshFirstLayerIsAHexagon) {
  const auto v = MakeFormation({.shape = Shape::kMesh, .count = 8, .min_distance_m = 10});
  ExpectAt(v[0], 0, 0, 0);
  for (int i = 1; i <= 6; ++i) {
    const double a = (i - 1) * std::numbers::pi / 3;
    ExpectAt(v[i], 10 * std::cos(a), 10 * std::sin(a), 0);
  }
  ExpectAt(v[7], 20, 0, 0);  // second layer starts on the +x corner
}

TEST(Formation, EveryShapeKeepsTheMinimumSpacing) {
  for (Shape s : {Shape::kLinear, Shape::kCircle, Shape::kMatrix, Shape::kMesh, Shape::kRandom}) {
    for (int n : {1, 2, 3, 5, 7, 8, 9, 25, 100, 333}) {
      const auto v = MakeFormation({.shape = s,
                                    .count = n,
                                    .min_distance_m = 12.5,
                                    .centre = {3, -4, 0},
                                    .heading_rad = 0.7,
                                    .altitude_m = 40,
                                    .seed = 99});
      ASSERT_EQ(static_cast<int>(v.size()), n) << ShapeNames().Name(s);
      if (n > 1) {
        EXPECT_GE(MinSpacing(v), 12.5 * (1 - 1e-12)) << ShapeNames().Name(s) << " n=" << n;
      }
      for (const Vec3& p : v) EXPECT_EQ(p.z(), 40.0);
    }
  }
}

TEST(Formation, RandomIsSeededAndBitStable) {
  FormationParams p{.shape = Shape::kRandom, .count = 200, .min_distance_m = 10, .seed = 7};
  const auto a = MakeFormation(p);
  const auto b = MakeFormation(p);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)), 0);
  p.seed = 8;
  const auto c = MakeFormation(p);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(Vec3)), 0);
}

TEST(Formation, RejectsBadInput) {
  try {
    MakeFormation({.shape = Shape::kLinear, .count = 0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "formation: count: 0 is not allowed, need at least 1 UAV");
  }
  EXPECT_THROW(MakeFormation({.shape = Shape::kLinear, .count = 3, .min_distance_m = 0}),
               std::invalid_argument);
  EXPECT_EQ(ShapeNames().Find("mesh"), Shape::kMesh);
  EXPECT_EQ(ShapeNames().Joined(), "linear, circle, matrix, mesh, random");
}

}  // namespace
}  // namespace swarmsim::formation
