// How close the UAVs come during the mobility phase when every UAV of a stage
// starts together and flies its straight leg at the same constant speed, then
// holds: the thesis's measure (§7.1.2) on the ideal motion. A potential
// collision is a pair of UAVs closer than a threshold (thesis: 5 m, the GPS
// error) at some moment. Exact: the distance of two such motions is piecewise
// quadratic in time and is minimised piece by piece.
//
// Bus: none (library only).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "swarmsim/reconfig/plan.h"

namespace swarmsim::reconfig {

// Speeds of the ideal motion.
struct MotionParams {
  double horizontal_mps = 5.0;  // Move_XY speed, m/s, > 0
  double vertical_mps = 2.0;    // Move_Z and Move_Z_Initial speed, m/s, > 0 (thesis: 2 m/s)
};

// Closest approach of two UAVs that leave a0 and b0 at t = 0 with speed
// `speed_mps` towards a1 and b1 and hold there, m.
double SimultaneousMinDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1,
                               double speed_mps);

// Encounters of one reconfiguration.
struct Encounters {
  std::array<double, kStages> min_distance_m{};  // closest pair distance per stage, m
  int potential_collisions = 0;                  // pairs closer than the threshold in any stage
  std::vector<std::array<int, 2>> colliding;     // those pairs (a < b), sorted
};

// Encounters of the stage motion of `way` (StageWaypoints) with pairs closer than
// `threshold_m` counted. Fewer than two UAVs: distances are +infinity, no pairs.
Encounters StageEncounters(std::span<const std::array<Vec3, kStages + 1>> way,
                           const MotionParams& motion, double threshold_m);

}  // namespace swarmsim::reconfig
