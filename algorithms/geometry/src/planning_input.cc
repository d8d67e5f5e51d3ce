#include "swarmsim/geometry/planning_input.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace swarmsim::geometry {
namespace {

// %g of a value: short for huge and tiny ones (std::to_string writes 1e300 with 300 digits).
std::string Short(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

// The first coordinate of `p` that is out of bounds, as a problem text; empty if none.
std::string PositionProblem(const Vec3& p) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(p[k])) return "has a coordinate that is not finite";
  }
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(p[k]) > kMaxCoordinateM) {
      return "has a coordinate beyond ±" + Short(kMaxCoordinateM) + " m (" + Short(p[k]) + ")";
    }
  }
  return {};
}

}  // namespace

void CheckPositions(std::span<const Vec3> points, std::string_view key) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string problem = PositionProblem(points[i]);
    if (!problem.empty()) {
      throw std::invalid_argument(std::string(key) + ": position " + std::to_string(i) + " " +
                                  problem);
    }
  }
}

void CheckPosition(const Vec3& point, std::string_view key) {
  const std::string problem = PositionProblem(point);
  if (!problem.empty()) throw std::invalid_argument(std::string(key) + " " + problem);
}

void CheckAngle(double angle_rad, std::string_view key) {
  if (!std::isfinite(angle_rad)) throw std::invalid_argument(std::string(key) + ": must be finite");
}

void CheckLength(double length_m, std::string_view key, std::string_view what, bool allow_zero) {
  const bool sign_ok = allow_zero ? length_m >= 0.0 : length_m > 0.0;
  if (!sign_ok || !std::isfinite(length_m)) {
    throw std::invalid_argument(std::string(key) + ": " + std::to_string(length_m) +
                                " is not allowed, need a finite " + std::string(what) +
                                (allow_zero ? " >= 0 m" : " > 0 m"));
  }
  if (length_m > kMaxCoordinateM) {
    throw std::invalid_argument(std::string(key) + ": " + Short(length_m) +
                                " is not allowed, need a " + std::string(what) + " of at most " +
                                Short(kMaxCoordinateM) + " m");
  }
}

}  // namespace swarmsim::geometry
