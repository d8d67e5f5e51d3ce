#include "swarmsim/formation/ground_layout.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "swarmsim/core/random.h"
#include "swarmsim/geometry/planning_input.h"
#include "swarmsim/geometry/planning_streams.h"

namespace swarmsim::formation {

Vec3 Centroid(const std::vector<Vec3>& positions) {
  if (positions.empty()) throw std::invalid_argument("formation: centroid of no positions");
  geometry::CheckPositions(positions, "formation: positions");
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : positions) sum += p;
  return (1.0 / static_cast<double>(positions.size())) * sum;
}

namespace {

// The seed of cluster `k` (0 large, 1 small) of a two-cluster layout of `seed`.
std::uint64_t ClusterSeed(std::uint64_t seed, int k) {
  return RandomStream::Key(seed, StreamComponent::kPlanning,
                           static_cast<std::uint32_t>(geometry::PlanningPurpose::kCluster),
                           static_cast<std::uint64_t>(k));
}

}  // namespace

std::vector<Vec3> MakeTwoClusters(const TwoClusterParams& p) {
  if (p.large_count < 1 || p.small_count < 1) {
    throw std::invalid_argument(
        "formation: two clusters: large_count and small_count must be >= 1");
  }
  geometry::CheckAngle(p.heading_rad, "formation: heading_rad");
  geometry::CheckLength(p.separation_m, "formation: two clusters: separation_m", "distance", false);
  const Vec3 dir{std::cos(p.heading_rad), std::sin(p.heading_rad), 0.0};
  FormationParams cluster{.shape = p.cluster_shape,
                          .count = p.large_count,
                          .min_distance_m = p.min_distance_m,
                          .centre = p.centre - (0.5 * p.separation_m) * dir,
                          .heading_rad = p.heading_rad,
                          .altitude_m = p.altitude_m,
                          .seed = ClusterSeed(p.seed, 0)};
  std::vector<Vec3> out = MakeFormation(cluster);
  cluster.count = p.small_count;
  cluster.centre = p.centre + (0.5 * p.separation_m) * dir;
  cluster.seed = ClusterSeed(p.seed, 1);
  const std::vector<Vec3> small = MakeFormation(cluster);
  for (const Vec3& s : small) {
    for (int i = 0; i < p.large_count; ++i) {
      if ((s - out[i]).norm() < p.min_distance_m) {
        throw std::invalid_argument("formation: two clusters: separation_m " +
                                    std::to_string(p.separation_m) +
                                    " makes the clusters overlap; increase it");
      }
    }
  }
  out.insert(out.end(), small.begin(), small.end());
  return out;
}

std::vector<Vec3> MakeRandomGround(int count, double min_distance_m, const Vec3& centre,
                                   std::uint64_t seed) {
  return MakeFormation({.shape = Shape::kRandom,
                        .count = count,
                        .min_distance_m = min_distance_m,
                        .centre = centre,
                        .heading_rad = 0.0,
                        .altitude_m = 0.0,
                        .seed = seed});
}

std::vector<Vec3> MakeShiftedAir(const std::vector<Vec3>& ground, FormationParams air,
                                 const Vec3& shift) {
  geometry::CheckPositions(ground, "formation: ground");
  geometry::CheckPosition(shift, "formation: shift");
  const Vec3 c = Centroid(ground);
  air.centre = Vec3(c.x() + shift.x(), c.y() + shift.y(), 0.0);
  return MakeFormation(air);
}

}  // namespace swarmsim::formation
