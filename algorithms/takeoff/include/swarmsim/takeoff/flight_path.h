// The take-off flight path of one UAV (thesis §5.1.3.3, Fig. 5.7): climb
// vertically to safety altitude SA1, fly diagonally to SA2 right below the
// slot, climb vertically into the slot. Local ENU metres.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::takeoff {

// Where the diagonal starts and ends.
struct PathParams {
  double sa1_height_m = 10.0;      // SA1: height of the first vertical climb above the
                                   // ground position, m (thesis: "typically 10 m"), ≥ 0
  double sa2_below_slot_m = 10.0;  // SA2: how far below its slot a UAV ends the diagonal,
                                   // m, ≥ 0; ≥ the safety distance keeps diagonals clear
                                   // of UAVs already hovering in their slots
};

// Vertices of one path: ground, SA1 point, SA2 point, slot. z never
// decreases along it.
struct FlightPath {
  std::array<Vec3, 4>
      vertex;  // [0] ground, [1] above ground at SA1, [2] below slot at SA2, [3] slot
};

// The 3-segment path from `ground` to `slot`. Throws std::invalid_argument
// if a height is negative, not finite or beyond geometry::kMaxCoordinateM, a
// position fails geometry::CheckPositions, or if SA1 would be above SA2
// (slot.z − sa2_below_slot_m < ground.z + sa1_height_m).
FlightPath MakeFlightPath(const Vec3& ground, const Vec3& slot, const PathParams& params);

// Paths of all UAVs: UAV i flies ground[i] → air[slot_of_uav[i]]. Same
// validation (positions keyed "ground", "air"); throws std::invalid_argument if sizes differ or a
// slot index is out of range.
std::vector<FlightPath> MakeFlightPaths(std::span<const Vec3> ground, std::span<const Vec3> air,
                                        std::span<const int> slot_of_uav, const PathParams& params);

// Length of the path along its three segments, m.
double PathLength(const FlightPath& path);

// The point at arc length s (clamped to [0, PathLength]) along the path, m.
Vec3 PointAt(const FlightPath& path, double s_m);

}  // namespace swarmsim::takeoff
