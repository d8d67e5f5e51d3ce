#include "swarmsim/geometry/segment_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "swarmsim/core/random.h"
#include "swarmsim/geometry/planning_streams.h"

namespace swarmsim::geometry {
namespace {

// Dense numerical reference: N + 1 evenly spaced points on each segment, each
// against the other segment by exact projection. The distance from a point
// moving along one segment to the other segment is 1-Lipschitz and convex,
// so with spacing h the sampled minimum is within h/2 of the true one
// (h ≤ 100 m / 200000 = 0.5 mm here).
double SampledDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  constexpr int kN = 200000;
  double best = 1e300;
  for (int k = 0; k <= kN; ++k) {
    const double u = static_cast<double>(k) / kN;
    best = std::min(best, PointSegmentDistance(p0 + u * (p1 - p0), q0, q1));
    best = std::min(best, PointSegmentDistance(q0 + u * (q1 - q0), p0, p1));
  }
  return best;
}

Vec3 RandomPoint(RandomStream& rng, double half) {
  return {rng.Uniform(-half, half), rng.Uniform(-half, half), rng.Uniform(-half, half)};
}

// Segment p0p1 and segment q0q1.
struct SegmentPair {
  Vec3 p0, p1, q0, q1;
};

void ExpectAgrees(const SegmentPair& pair) {
  const auto& [p0, p1, q0, q1] = pair;
  const SegmentClosest c = ClosestSegmentPoints(p0, p1, q0, q1);
  const double sampled = SampledDistance(p0, p1, q0, q1);
  EXPECT_NEAR(c.distance_m, sampled, 1e-3);
  // The exact minimum can never exceed any sample.
  EXPECT_LE(c.distance_m, sampled + 1e-9);
  // The returned parameters realise the returned distance.
  EXPECT_NEAR((p0 + c.s * (p1 - p0) - (q0 + c.t * (q1 - q0))).norm(), c.distance_m, 1e-9);
}

// Four random points within 30 m of the origin on every axis.
SegmentPair AnyPair(RandomStream& rng) {
  return {RandomPoint(rng, 30), RandomPoint(rng, 30), RandomPoint(rng, 30), RandomPoint(rng, 30)};
}

// Parallel segments: same direction, opposite direction, overlapping and disjoint spans.
SegmentPair ParallelPair(RandomStream& rng) {
  const Vec3 p0 = RandomPoint(rng, 30);
  const Vec3 dir = RandomPoint(rng, 20);
  const Vec3 q = p0 + RandomPoint(rng, 10);  // a point of the other segment's line
  const double a = rng.Uniform(-1.5, 1.5);
  const double b = rng.Uniform(-1.5, 1.5);
  return {p0, p0 + dir, q + a * dir, q + b * dir};
}

// Segments that cross at a random point strictly inside both.
SegmentPair CrossingPair(RandomStream& rng) {
  const Vec3 x = RandomPoint(rng, 30);
  const Vec3 u = RandomPoint(rng, 20);
  const Vec3 w = RandomPoint(rng, 20);
  const double s = rng.Uniform(0.05, 0.95);
  const double t = rng.Uniform(0.05, 0.95);
  const Vec3 p0 = x - s * u;
  const Vec3 q0 = x - t * w;
  return {p0, p0 + u, q0, q0 + w};
}

// `count` pairs drawn by `draw` from the planning-instance stream of `seed`.
std::vector<SegmentPair> Draw(std::uint64_t seed, int count, SegmentPair (*draw)(RandomStream&)) {
  RandomStream rng(seed, StreamComponent::kPlanning, PlanningPurpose::kInstances);
  std::vector<SegmentPair> pairs;
  pairs.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) pairs.push_back(draw(rng));
  return pairs;
}

TEST(SegmentDistance, RandomPairsAgreeWithDenseSampling) {
  for (const SegmentPair& pair : Draw(1, 60, AnyPair)) ExpectAgrees(pair);
}

TEST(SegmentDistance, ParallelPairsAgreeWithDenseSampling) {
  for (const SegmentPair& pair : Draw(2, 30, ParallelPair)) ExpectAgrees(pair);
  // Collinear, overlapping: distance 0; collinear, disjoint: gap 5 m.
  EXPECT_DOUBLE_EQ(SegmentDistance({0, 0, 0}, {10, 0, 0}, {5, 0, 0}, {20, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(SegmentDistance({0, 0, 0}, {10, 0, 0}, {15, 0, 0}, {20, 0, 0}), 5.0);
  // Parallel vertical climbs 7 m apart (two UAVs side by side).
  EXPECT_DOUBLE_EQ(SegmentDistance({0, 0, 0}, {0, 0, 10}, {7, 0, 3}, {7, 0, 30}), 7.0);
}

TEST(SegmentDistance, IntersectingPairsAreAtZero) {
  for (const SegmentPair& pair : Draw(3, 30, CrossingPair)) {
    EXPECT_NEAR(SegmentDistance(pair.p0, pair.p1, pair.q0, pair.q1), 0.0, 1e-9);
    ExpectAgrees(pair);
  }
}

TEST(SegmentDistance, ClampedCasesAgreeWithDenseSampling) {
  // Lines cross but the closest points lie outside one or both segments (the
  // case the thesis's text dismisses as "no danger" when both are outside).
  ExpectAgrees({{0, 0, 0}, {10, 0, 0}, {12, -5, 1}, {12, 5, 1}});  // one outside
  ExpectAgrees({{0, 0, 0}, {10, 0, 0}, {12, 2, 1}, {12, 12, 1}});  // both outside
  ExpectAgrees({{0, 0, 0}, {0, 0, 10}, {3, 0, 12}, {30, 0, 20}});  // vertical vs diagonal
  EXPECT_NEAR(SegmentDistance({0, 0, 0}, {10, 0, 0}, {12, 2, 1}, {12, 12, 1}), 3.0, 1e-12);
}

TEST(SegmentDistance, DegenerateSegments) {
  EXPECT_DOUBLE_EQ(SegmentDistance({1, 2, 3}, {1, 2, 3}, {4, 6, 3}, {4, 6, 3}), 5.0);
  EXPECT_DOUBLE_EQ(SegmentDistance({0, 0, 0}, {0, 0, 0}, {-5, 3, 0}, {5, 3, 0}), 3.0);
  EXPECT_DOUBLE_EQ(SegmentDistance({-5, 3, 0}, {5, 3, 0}, {0, 0, 0}, {0, 0, 0}), 3.0);
}

}  // namespace
}  // namespace swarmsim::geometry
