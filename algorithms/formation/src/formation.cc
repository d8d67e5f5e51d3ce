#include "swarmsim/formation/formation.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "offsets.h"
#include "swarmsim/geometry/planning_input.h"

namespace swarmsim::formation {

std::vector<Vec3> FormationOffsets(Shape shape, int count, double min_distance_m,
                                   std::uint64_t seed) {
  if (count < 1) {
    throw std::invalid_argument("formation: count: " + std::to_string(count) +
                                " is not allowed, need at least 1 UAV");
  }
  geometry::CheckLength(min_distance_m, "formation: min_distance_m", "distance", false);
  switch (shape) {
    case Shape::kLinear:
      return detail::LinearOffsets(count, min_distance_m);
    case Shape::kCircle:
      return detail::CircleOffsets(count, min_distance_m);
    case Shape::kMatrix:
      return detail::MatrixOffsets(count, min_distance_m);
    case Shape::kMesh:
      return detail::MeshOffsets(count, min_distance_m);
    case Shape::kRandom:
      return detail::RandomOffsets(count, min_distance_m, seed);
  }
  throw std::invalid_argument("formation: unknown shape");
}

std::vector<Vec3> MakeFormation(const FormationParams& p) {
  geometry::CheckAngle(p.heading_rad, "formation: heading_rad");
  geometry::CheckPosition(p.centre, "formation: centre");
  geometry::CheckPosition(Vec3(0.0, 0.0, p.altitude_m), "formation: altitude_m");
  std::vector<Vec3> out = FormationOffsets(p.shape, p.count, p.min_distance_m, p.seed);
  const double c = std::cos(p.heading_rad);
  const double s = std::sin(p.heading_rad);
  for (Vec3& v : out) {
    v = Vec3(p.centre.x() + c * v.x() - s * v.y(), p.centre.y() + s * v.x() + c * v.y(),
             p.altitude_m);
  }
  return out;
}

const EnumTable<Shape>& ShapeNames() {
  static const EnumTable<Shape> table{{Shape::kLinear, "linear"},
                                      {Shape::kCircle, "circle"},
                                      {Shape::kMatrix, "matrix"},
                                      {Shape::kMesh, "mesh"},
                                      {Shape::kRandom, "random"}};
  return table;
}

}  // namespace swarmsim::formation
