// Private: the local offset rule of each formation shape.
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::formation::detail {

// Offsets 0, −d, +d, −2d, +2d, … along x.
std::vector<Vec3> LinearOffsets(int count, double d);
// Centre, then a ring of radius d (count ≤ 7) or d / (2·sin(π/(count−1))).
std::vector<Vec3> CircleOffsets(int count, double d);
// Integer grid points ordered by distance from the centre, then by angle.
std::vector<Vec3> MatrixOffsets(int count, double d);
// Triangular lattice in hexagonal layers of 6k points.
std::vector<Vec3> MeshOffsets(int count, double d);
// Jittered cells of 1.4·d chosen at random from a grid about twice as large
// as needed; spacing ≥ d by construction. Draws from the stream
// (seed, kPlanning, PlanningPurpose::kFormation).
std::vector<Vec3> RandomOffsets(int count, double d, std::uint64_t seed);

}  // namespace swarmsim::formation::detail
