// A position in local ENU metres (x east, y north, z up from the ground).
#pragma once

#include <cmath>

namespace swarmsim::netsim {

// A 3-D point or vector, metres.
struct Vec3 {
  double x = 0;  // east, m
  double y = 0;  // north, m
  double z = 0;  // up, m
  // Field-wise equality (bitwise for non-NaN values).
  bool operator==(const Vec3&) const = default;
};

// Euclidean distance between a and b, metres.
inline double Distance(const Vec3& a, const Vec3& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace swarmsim::netsim
