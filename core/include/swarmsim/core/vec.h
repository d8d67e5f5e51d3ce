// Vectors, quaternions and small matrices: Eigen's fixed-size types, the one
// linear-algebra vocabulary of every component. Fixed-size Eigen objects are
// inline and never allocate, so they serve the per-UAV hot loops as well as
// plain structs do.
//
// Frames (docs/engine.md): world = local ENU (x east, y north, z up) in metres
// from the scenario origin; body = FLU (x forward, y left, z up). The unit of a
// vector is given by the name of the variable or field that holds it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace swarmsim {

/// A 2-vector (x, y); e.g. a footprint vertex, ENU [m].
using Vec2 = Eigen::Vector2d;
/// A 3-vector (x, y, z); e.g. an ENU position [m] or a body-frame rate [rad/s].
using Vec3 = Eigen::Vector3d;
/// A unit quaternion; an attitude rotates body (FLU) vectors into the world (ENU).
using Quat = Eigen::Quaterniond;
/// A 3x3 matrix (rotations, inertia tensors).
using Mat3 = Eigen::Matrix3d;

/// Euclidean norm of the horizontal (x, y) part of `v`.
inline double NormXy(const Vec3& v) { return std::hypot(v.x(), v.y()); }

/// `v` with its horizontal (x, y) part scaled down to at most `limit` in norm
/// (z unchanged); `limit` >= 0.
inline Vec3 LimitXy(Vec3 v, double limit) {
  const double n = NormXy(v);
  if (n > limit && n > 0.0) v.head<2>() *= limit / n;
  return v;
}

/// The rotation about +z by `yaw_rad` (ENU heading, counter-clockwise from east).
inline Quat YawRotation(double yaw_rad) { return Quat(Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ())); }

/// Heading of `attitude`: the angle of its body x axis projected on the x-y plane,
/// counter-clockwise from east [rad], in (-pi, pi].
inline double YawOf(const Quat& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

/// A Vec3 from the first three elements of `a` (e.g. an LCM `double[3]`).
inline Vec3 ToVec3(const double* a) { return Vec3(a[0], a[1], a[2]); }

/// Writes `v` into the first three elements of `a`.
inline void CopyTo(const Vec3& v, double* a) {
  a[0] = v.x();
  a[1] = v.y();
  a[2] = v.z();
}

}  // namespace swarmsim
