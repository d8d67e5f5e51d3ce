// Swarm formations (thesis §3.3, ArduSim's placement rules): the positions a
// swarm takes in the air or on the ground, as local ENU points in metres.
// Pure functions of their parameters; the random layout draws from the stream
// (seed, kPlanning, PlanningPurpose::kFormation) (swarmsim/geometry/
// planning_streams.h), so equal parameters give bit-identical positions.
//
// Bus: none (library only).
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::formation {

// Formation shapes.
enum class Shape {
  kLinear,  // a line along the local x axis: offsets 0, −d, +d, −2d, +2d, …
  kCircle,  // one UAV at the centre, the others on a ring
  kMatrix,  // square grid, filled from the centre outwards
  kMesh,    // compact triangular mesh in hexagonal layers of 6k
  kRandom,  // seeded random positions with guaranteed minimum spacing
};

// Parameters of a regular formation.
struct FormationParams {
  Shape shape = Shape::kMatrix;  // layout rule
  int count = 1;                 // number of positions, ≥ 1
  double min_distance_m = 10.0;  // minimum spacing between any two positions, m, > 0
  Vec3 centre = Vec3::Zero();    // position of the centre UAV (index 0; for kRandom the
                                 // layout's centre), m; its z is ignored
  double heading_rad = 0.0;      // rotation of the formation's local x axis,
                                 // counter-clockwise from east, rad
  double altitude_m = 0.0;       // z of every position, m
  std::uint64_t seed = 0;        // seed of the kRandom layout's stream (kRandom only)
};

// Positions of the formation: `count` points, index 0 the centre UAV (except
// for kRandom, whose index 0 is the cell nearest the centre). Throws
// std::invalid_argument if count < 1, min_distance_m fails
// geometry::CheckLength, centre or altitude_m is not finite or beyond
// ±geometry::kMaxCoordinateM, or heading_rad is not finite.
std::vector<Vec3> MakeFormation(const FormationParams& params);

// Local offsets of a formation before rotation and translation (x along the
// formation axis, y to its left, z = 0), m. Same validation as MakeFormation.
std::vector<Vec3> FormationOffsets(Shape shape, int count, double min_distance_m,
                                   std::uint64_t seed);

// The names used in scenario files: "linear", "circle", "matrix", "mesh", "random".
const EnumTable<Shape>& ShapeNames();

}  // namespace swarmsim::formation
