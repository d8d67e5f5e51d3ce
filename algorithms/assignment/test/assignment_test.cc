#include "swarmsim/assignment/assignment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "swarmsim/core/random.h"
#include "swarmsim/formation/formation.h"
#include "swarmsim/formation/ground_layout.h"
#include "swarmsim/geometry/planning_streams.h"

namespace swarmsim::assignment {
namespace {

using formation::Shape;

AssignmentParams With(Method m) { return {.method = m}; }

// Random ground positions 10 m apart (seed 1) and the air formation `shape` at 30 m, `n` each.
struct Instance {
  std::vector<Vec3> ground, air;
};
Instance RandomGroundTo(Shape shape, int n) {
  return {formation::MakeRandomGround(n, 10, Vec3::Zero(), 1),
          formation::MakeFormation({.shape = shape, .count = n, .altitude_m = 30})};
}

// Worked by hand from Algorithm 4.2 (all positions in the plane z = 0 and on
// the x axis, so every distance is a difference of x):
//   ground g0 = 0, g1 = 4, g2 = 8          → centre (line 1) = 4
//   air    a0 = 5, a1 = −2, a2 = 6
//   distance to the centre (2–5):  a0: 1, a1: 6, a2: 2
//   descending order (6):          a1, a2, a0
//   a1 = −2: g0 2, g1 6, g2 10     → g0
//   a2 =  6: g1 2, g2 2 (tie)      → g1 (strict <, lowest id first)
//   a0 =  5: g2 3                  → g2
//   slot_of_uav = {1, 2, 0}, total 2 + 2 + 3 = 7 m.
// The optimum is {1, 0, 2} with 2 + 1 + 2 = 5 m.
TEST(Assignment, HeuristicReproducesTheHandWorkedInstance) {
  const std::vector<Vec3> ground{{0, 0, 0}, {4, 0, 0}, {8, 0, 0}};
  const std::vector<Vec3> air{{5, 0, 0}, {-2, 0, 0}, {6, 0, 0}};
  const AssignmentResult h = Assign(ground, air, With(Method::kHeuristic));
  EXPECT_EQ(h.slot_of_uav, (std::vector<int>{1, 2, 0}));
  EXPECT_DOUBLE_EQ(h.report.total_distance_m, 7.0);
  const AssignmentResult k = Assign(ground, air, With(Method::kKuhnMunkres));
  EXPECT_EQ(k.slot_of_uav, (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(k.report.total_distance_m, 5.0);
  const AssignmentResult b = Assign(ground, air, With(Method::kBruteForce));
  EXPECT_EQ(b.slot_of_uav, (std::vector<int>{1, 0, 2}));
}

TEST(Assignment, KuhnMunkresEqualsBruteForceAndBeatsHeuristic) {
  RandomStream rng(2024, StreamComponent::kPlanning, geometry::PlanningPurpose::kInstances);
  int strictly_better = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 1 + trial % 9;
    std::vector<Vec3> ground(n), air(n);
    for (auto& p : ground) p = {rng.Uniform(-50, 50), rng.Uniform(-50, 50), 0};
    for (auto& p : air) p = {rng.Uniform(-50, 50), rng.Uniform(-50, 50), rng.Uniform(10, 40)};
    const double brute = Assign(ground, air, With(Method::kBruteForce)).report.total_distance_m;
    const double kma = Assign(ground, air, With(Method::kKuhnMunkres)).report.total_distance_m;
    const double heur = Assign(ground, air, With(Method::kHeuristic)).report.total_distance_m;
    EXPECT_NEAR(kma, brute, 1e-9 * brute) << "trial " << trial << " n=" << n;
    EXPECT_LE(kma, heur + 1e-9) << "trial " << trial;
    if (kma < heur - 1e-9) ++strictly_better;
  }
  EXPECT_GT(strictly_better, 30);  // the heuristic is not optimal in general
}

TEST(Assignment, KuhnMunkresNeverWorseThanHeuristicOnFormations) {
  for (Shape s : {Shape::kLinear, Shape::kCircle, Shape::kMatrix, Shape::kMesh}) {
    for (int n : {9, 50, 300}) {
      const auto ground = formation::MakeRandomGround(n, 10, Vec3::Zero(), 3);
      const auto air = formation::MakeFormation(
          {.shape = s, .count = n, .min_distance_m = 20, .altitude_m = 30});
      const auto k = Assign(ground, air, With(Method::kKuhnMunkres));
      const auto h = Assign(ground, air, With(Method::kHeuristic));
      EXPECT_LE(k.report.total_distance_m, h.report.total_distance_m + 1e-9)
          << formation::ShapeNames().Name(s) << " n=" << n;
      if (n <= 9) {
        const auto b = Assign(ground, air, With(Method::kBruteForce));
        EXPECT_NEAR(k.report.total_distance_m, b.report.total_distance_m, 1e-9);
      }
    }
  }
}

TEST(Assignment, BruteForceRefusesElevenUavs) {
  const Instance eleven = RandomGroundTo(Shape::kMatrix, 11);
  EXPECT_THAT([&] { Assign(eleven.ground, eleven.air, With(Method::kBruteForce)); },
              testing::ThrowsMessage<std::invalid_argument>(testing::StrEq(
                  "assignment: brute_force accepts at most 10 UAVs (it tries all n! permutations), "
                  "got 11; use kuhn_munkres for an exact assignment of more UAVs")));
}

TEST(Assignment, BruteForceTakesTen) {
  const auto [ground, air] = RandomGroundTo(Shape::kCircle, 10);
  const auto b = Assign(ground, air, With(Method::kBruteForce));
  const auto k = Assign(ground, air, With(Method::kKuhnMunkres));
  EXPECT_NEAR(b.report.total_distance_m, k.report.total_distance_m, 1e-9);
}

TEST(Assignment, RandomIsSeededPermutation) {
  const auto [ground, air] = RandomGroundTo(Shape::kMatrix, 50);
  AssignmentParams p{.method = Method::kRandom, .seed = 5};
  const auto a = Assign(ground, air, p);
  const auto b = Assign(ground, air, p);
  EXPECT_EQ(a.slot_of_uav, b.slot_of_uav);
  p.seed = 6;
  EXPECT_NE(Assign(ground, air, p).slot_of_uav, a.slot_of_uav);
  const auto k = Assign(ground, air, With(Method::kKuhnMunkres));
  EXPECT_GT(a.report.total_distance_m, k.report.total_distance_m);
}

TEST(Assignment, ReportsPotentialCollisions) {
  // UAV 0 flies (0,0,0) → (20,0,20); UAV 1 (20,0,0) → (0,0,20): the paths
  // cross at (10,0,10). UAV 2 is far away.
  const std::vector<Vec3> ground{{0, 0, 0}, {20, 0, 0}, {500, 0, 0}};
  const std::vector<Vec3> air{{20, 0, 20}, {0, 0, 20}, {500, 0, 20}};
  const AssignmentReport r = Evaluate(ground, air, std::vector<int>{0, 1, 2}, 5.0);
  EXPECT_EQ(r.potential_collisions, 1);
  const AssignmentReport s = Evaluate(ground, air, std::vector<int>{1, 0, 2}, 5.0);
  EXPECT_EQ(s.potential_collisions, 0);
  EXPECT_EQ(Evaluate(ground, air, std::vector<int>{1, 0, 2}, 5.0, false).potential_collisions, -1);
}

TEST(Assignment, RejectsMismatchedCounts) {
  const std::vector<Vec3> ground(3, Vec3::Zero()), air(2, Vec3::Zero());
  EXPECT_THAT([&] { Assign(ground, air, {}); },
              testing::ThrowsMessage<std::invalid_argument>(testing::StrEq(
                  "assignment: 3 ground positions but 2 air slots; the counts must be equal")));
  EXPECT_THROW(Evaluate(std::vector<Vec3>(2, Vec3::Zero()), std::vector<Vec3>(2, Vec3::Zero()),
                        std::vector<int>{0, 0}, 5),
               std::invalid_argument);
  EXPECT_EQ(MethodNames().Find("kuhn_munkres"), Method::kKuhnMunkres);
  EXPECT_EQ(MethodNames().Find("hungarian"), std::nullopt);
}

// Non-finite and huge coordinates, and collision distances that are not a
// positive distance, are exceptions naming the parameter (a collision
// distance of −1 or NaN used to report 0 collisions on crossing paths).
TEST(Assignment, RejectsPositionsAndCollisionDistancesOutOfRange) {
  const std::vector<Vec3> ground{{0, 0, 0}, {10, 0, 0}}, air{{0, 0, 30}, {10, 0, 30}};
  EXPECT_EQ(Evaluate(ground, air, std::vector<int>{1, 0}, 1.0).potential_collisions, 1);
  for (double bad : {-1.0, 0.0, std::nan("")}) {
    EXPECT_THAT([&] { Evaluate(ground, air, std::vector<int>{1, 0}, bad); },
                testing::ThrowsMessage<std::invalid_argument>(
                    testing::HasSubstr("collision_distance_m: ")));
    AssignmentParams p{.collision_distance_m = bad};
    EXPECT_THROW(Assign(ground, air, p), std::invalid_argument);
  }
  EXPECT_THAT([&] { Evaluate(ground, air, std::vector<int>{1, 0}, -1.0); },
              testing::ThrowsMessage<std::invalid_argument>(testing::StrEq(
                  "collision_distance_m: -1.000000 is not allowed, need a finite distance > 0 m")));
  for (double huge : {1e155, 1e300, -1e300}) {
    for (Method m : {Method::kBruteForce, Method::kHeuristic, Method::kKuhnMunkres, Method::kRandom}) {
      std::vector<Vec3> far = air;
      far[1].y() = huge;
      EXPECT_THAT([&] { Assign(ground, far, With(m)); },
                  testing::ThrowsMessage<std::invalid_argument>(
                      testing::StartsWith("air: position 1 has a coordinate beyond ±1e+09 m")));
    }
  }
  std::vector<Vec3> nan_ground = ground;
  nan_ground[0].z() = std::nan("");
  EXPECT_THAT([&] { Assign(nan_ground, air, {}); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::StrEq("ground: position 0 has a coordinate that is not finite")));
}

}  // namespace
}  // namespace swarmsim::assignment
