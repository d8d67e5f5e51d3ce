// Small inline vector/quaternion algebra for the engine's hot loops (no Eigen:
// keeps translation units light and the per-UAV step allocation-free).
#pragma once

#include <cmath>

#include "swarmsim/engine/types.h"

namespace swarmsim::engine {

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3& operator+=(Vec3& a, Vec3 b) {
  a = a + b;
  return a;
}
inline Vec3& operator-=(Vec3& a, Vec3 b) {
  a = a - b;
  return a;
}
inline double Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 Cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double Norm(Vec3 a) { return std::sqrt(Dot(a, a)); }
inline double NormXy(Vec3 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
inline Vec3 Hadamard(Vec3 a, Vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

inline Quat operator*(Quat a, Quat b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Quat Conjugate(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }
inline Quat Normalized(Quat q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}
// Rotates v by q (body -> world when q is the attitude).
inline Vec3 Rotate(Quat q, Vec3 v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * Cross(u, v);
  return v + q.w * t + Cross(u, t);
}
// Rotates v by q^-1 (world -> body).
inline Vec3 RotateInverse(Quat q, Vec3 v) { return Rotate(Conjugate(q), v); }
// Body z axis in world coordinates.
inline Vec3 BodyZ(Quat q) {
  return {2.0 * (q.x * q.z + q.w * q.y), 2.0 * (q.y * q.z - q.w * q.x),
          1.0 - 2.0 * (q.x * q.x + q.y * q.y)};
}
// Yaw (heading from +x, CCW) of an attitude.
inline double Yaw(Quat q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}
inline Quat YawQuat(double yaw) { return {std::cos(0.5 * yaw), 0.0, 0.0, std::sin(0.5 * yaw)}; }

// Quaternion from a rotation matrix given by its columns (orthonormal).
inline Quat QuatFromAxes(Vec3 cx, Vec3 cy, Vec3 cz) {
  const double tr = cx.x + cy.y + cz.z;
  Quat q;
  if (tr > 0.0) {
    const double s = 0.5 / std::sqrt(tr + 1.0);
    q = {0.25 / s, (cy.z - cz.y) * s, (cz.x - cx.z) * s, (cx.y - cy.x) * s};
  } else if (cx.x > cy.y && cx.x > cz.z) {
    const double s = 2.0 * std::sqrt(1.0 + cx.x - cy.y - cz.z);
    q = {(cy.z - cz.y) / s, 0.25 * s, (cy.x + cx.y) / s, (cz.x + cx.z) / s};
  } else if (cy.y > cz.z) {
    const double s = 2.0 * std::sqrt(1.0 + cy.y - cx.x - cz.z);
    q = {(cz.x - cx.z) / s, (cy.x + cx.y) / s, 0.25 * s, (cz.y + cy.z) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + cz.z - cx.x - cy.y);
    q = {(cx.y - cy.x) / s, (cz.x + cx.z) / s, (cz.y + cy.z) / s, 0.25 * s};
  }
  return Normalized(q);
}

inline double Clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }
// Scales the xy part of v down to at most `limit` in norm.
inline Vec3 LimitXy(Vec3 v, double limit) {
  const double n = NormXy(v);
  if (n > limit && n > 0.0) {
    const double s = limit / n;
    v.x *= s;
    v.y *= s;
  }
  return v;
}

}  // namespace swarmsim::engine
