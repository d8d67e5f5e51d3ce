// Ground layouts for the assignment and take-off experiments, including the
// thesis's irregular ones (Figs. 4.10 and 4.11). Positions are local ENU
// points in metres.
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/formation/formation.h"

namespace swarmsim::formation {

// Two clusters of different sizes on the ground (thesis Fig. 4.11: 20 and 5
// UAVs, far apart, the air formation between them).
struct TwoClusterParams {
  int large_count = 20;                  // UAVs in the large cluster (first indices), ≥ 1
  int small_count = 5;                   // UAVs in the small cluster (last indices), ≥ 1
  Shape cluster_shape = Shape::kMatrix;  // layout inside each cluster
  double min_distance_m = 50.0;          // spacing inside each cluster, m
  double separation_m = 500.0;           // distance between the two cluster centres, m
  Vec3 centre = Vec3::Zero();            // midpoint between the cluster centres, m; z ignored
  double heading_rad = 0.0;              // direction from the large to the small cluster,
                                         // counter-clockwise from east, rad
  double altitude_m = 0.0;               // z of every position, m
  std::uint64_t seed = 0;                // kRandom clusters: cluster k's formation seed is
                                         // RandomStream::Key(seed, kPlanning, kCluster, k)
};

// Positions of both clusters: the large cluster centred at centre − separation/2
// along the heading, the small one at centre + separation/2. Throws
// std::invalid_argument on bad counts or spacing, or if the clusters would
// come closer than min_distance_m.
std::vector<Vec3> MakeTwoClusters(const TwoClusterParams& params);

// Random ground layout: `count` UAVs at least `min_distance_m` apart
// (thesis §5.2: 200 UAVs, 10 m). Same as MakeFormation with kRandom at
// altitude 0.
std::vector<Vec3> MakeRandomGround(int count, double min_distance_m, const Vec3& centre,
                                   std::uint64_t seed);

// The thesis's first irregular air formation (Fig. 4.10): `air` laid out
// around the ground layout's centre shifted by `shift` (x, y; z ignored), with
// its own (usually smaller) spacing. The centre is the mean of `ground`.
// Throws std::invalid_argument if ground is empty, a position or the shift is
// not finite or beyond ±geometry::kMaxCoordinateM.
std::vector<Vec3> MakeShiftedAir(const std::vector<Vec3>& ground, FormationParams air,
                                 const Vec3& shift);

// Mean of the positions (the formation centre of Algorithm 4.2), m. Summed in
// index order. Throws std::invalid_argument if empty or a position fails
// geometry::CheckPositions.
Vec3 Centroid(const std::vector<Vec3>& positions);

}  // namespace swarmsim::formation
