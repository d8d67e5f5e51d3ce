// Exact minimum distance between two 3-D line segments (the core of ED-CST,
// thesis §5.1.3.1), covering crossing, intersecting, parallel, collinear and
// degenerate (zero-length) segments. Points are local ENU metres.
#pragma once

#include "swarmsim/core/vec.h"

namespace swarmsim::geometry {

// Closest points of two segments P(s) = p0 + s·(p1 − p0) and
// Q(t) = q0 + t·(q1 − q0), s, t in [0, 1].
struct SegmentClosest {
  double distance_m = 0.0;  // minimum Euclidean distance, m
  double s = 0.0;           // parameter of the closest point on the first segment, [0, 1]
  double t = 0.0;           // parameter of the closest point on the second segment, [0, 1]
};

// Exact closest points between segments [p0, p1] and [q0, q1]. When the
// minimum is attained on a whole interval (parallel overlap) one of its
// points is returned.
SegmentClosest ClosestSegmentPoints(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

// Exact minimum distance between segments [p0, p1] and [q0, q1], m.
inline double SegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  return ClosestSegmentPoints(p0, p1, q0, q1).distance_m;
}

// Exact minimum distance between point p and segment [q0, q1], m.
double PointSegmentDistance(const Vec3& p, const Vec3& q0, const Vec3& q1);

}  // namespace swarmsim::geometry
