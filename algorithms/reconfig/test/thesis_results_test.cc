// The thesis's §7.1.2 planning results on the ideal stage motion (all UAVs of a
// stage start together at one speed; potential collision < 5 m; formations 10 m
// apart): Table 7.1's order of the approaches, Fig. 7.3's growth of the minimum
// number of sectors with the swarm, Fig. 7.4's easy and hard transitions.
#include <gtest/gtest.h>

#include "swarmsim/formation/formation.h"
#include "swarmsim/formation/ground_layout.h"
#include "swarmsim/reconfig/min_sectors.h"

namespace swarmsim::reconfig {
namespace {

using formation::Shape;

std::vector<Vec3> Formation(Shape shape, int n) {
  return formation::MakeFormation(
      {.shape = shape, .count = n, .min_distance_m = 10.0, .altitude_m = 30.0});
}

// The new formation as the master places it: centred on the centroid of the start positions.
std::vector<Vec3> Target(Shape shape, const std::vector<Vec3>& start) {
  return formation::MakeFormation({.shape = shape,
                                   .count = static_cast<int>(start.size()),
                                   .min_distance_m = 10.0,
                                   .centre = formation::Centroid(start),
                                   .altitude_m = 30.0});
}

Encounters Reconfigure(Approach approach, std::uint64_t seed) {
  const auto start = Formation(Shape::kLinear, 9), slots = Target(Shape::kMesh, start);
  const auto plan =
      PlanReconfiguration(start, slots, {.approach = approach, .sectors = 3, .seed = seed});
  return StageEncounters(StageWaypoints(start, plan), {}, 5.0);
}

// Mean potential collisions over seeds 1..50 (C and D do not depend on the seed).
double MeanCollisions(Approach approach) {
  double sum = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed)
    sum += Reconfigure(approach, seed).potential_collisions;
  return sum / 50.0;
}

TEST(ThesisResults, Table71OnlyKmaWithLayersIsCollisionFree) {
  const double a = MeanCollisions(Approach::kA), b = MeanCollisions(Approach::kB);
  const double c = MeanCollisions(Approach::kC), d = MeanCollisions(Approach::kD);
  // Thesis: A 4, B 2, C 2, D 0.
  EXPECT_GT(a, b + 2.0);
  EXPECT_GT(a, c + 2.0);
  EXPECT_NEAR(b, 2.0, 0.5);
  EXPECT_EQ(c, 2.0);
  EXPECT_EQ(d, 0.0);
  // Minimum distance during Move_XY: thesis C 3.58 m, D 6.15 m.
  EXPECT_NEAR(Reconfigure(Approach::kC, 1).min_distance_m[1], 3.58, 0.5);
  EXPECT_NEAR(Reconfigure(Approach::kD, 1).min_distance_m[1], 6.15, 0.5);
  EXPECT_GE(Reconfigure(Approach::kD, 1).min_distance_m[1], 5.0);
}

// Minimum sectors, with "none up to 64" counted as 65.
int MinSectors(Shape from, Shape to, int n) {
  const int s =
      MinSectorsCollisionFree(Formation(from, n), Target(to, Formation(from, n)), {}, {}, 5.0, 64);
  return s < 0 ? 65 : s;
}

TEST(ThesisResults, Fig73LargerSwarmsNeedMoreSectors) {
  for (Shape to : {Shape::kMatrix, Shape::kMesh, Shape::kCircle}) {
    double small = 0, large = 0;
    for (int n = 9; n <= 12; ++n) small += MinSectors(Shape::kLinear, to, n) / 4.0;
    for (int n = 22; n <= 25; ++n) large += MinSectors(Shape::kLinear, to, n) / 4.0;
    EXPECT_GT(large, 1.5 * small) << formation::ShapeNames().Name(to);
  }
  EXPECT_EQ(MinSectors(Shape::kLinear, Shape::kMesh, 9),
            3);  // Table 7.1's setup: the thesis's 3 sectors suffice
}

TEST(ThesisResults, Fig74MeshToMatrixIsEasyMatrixToLinearHard) {
  EXPECT_LE(MinSectors(Shape::kMesh, Shape::kMatrix, 15), 3);
  EXPECT_GE(MinSectors(Shape::kMatrix, Shape::kLinear, 15), 10);
}

}  // namespace
}  // namespace swarmsim::reconfig
