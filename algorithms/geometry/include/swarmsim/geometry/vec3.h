// A 3-D point or vector in the local ENU frame and the few operations the
// planners need. Header-only and dependency-free to keep translation units
// light.
#pragma once

#include <cmath>

namespace swarmsim::geometry {

// A point or displacement in local ENU coordinates (x east, y north, z up),
// metres.
struct Vec3 {
  double x = 0.0;  // east, m
  double y = 0.0;  // north, m
  double z = 0.0;  // up, m
};

// Component-wise sum.
constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
// Component-wise difference a - b.
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
// Scaling by s.
constexpr Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
// Exact component-wise equality.
constexpr bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
// Dot product.
constexpr double Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
// Cross product a × b.
constexpr Vec3 Cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// Squared Euclidean norm, m².
constexpr double Norm2(Vec3 a) { return Dot(a, a); }
// Euclidean norm, m.
inline double Norm(Vec3 a) { return std::sqrt(Norm2(a)); }
// 3-D Euclidean distance between two points, m.
inline double Distance(Vec3 a, Vec3 b) { return Norm(a - b); }

}  // namespace swarmsim::geometry
