#include "swarmsim/geometry/segment_distance.h"

#include <algorithm>

namespace swarmsim::geometry {
namespace {

double Clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

// Closest points of two segments (the classic derivation, e.g. Ericson,
// "Real-Time Collision Detection" §5.1.9): minimise |P(s) − Q(t)|² over the
// unit square. The unconstrained line–line solution is clamped to [0, 1] on
// one segment, the other parameter is recomputed from it and clamped, and if
// that clamp was active the first is recomputed once more. Because the
// objective is a convex quadratic this yields the exact minimum in every
// case; parallel lines (zero denominator) start from s = 0, which is one of
// the minimisers on the overlapping interval.
SegmentClosest ClosestSegmentPoints(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                    const Vec3& q1) {
  const Vec3 d1 = p1 - p0;
  const Vec3 d2 = q1 - q0;
  const Vec3 r = p0 - q0;
  const double a = d1.dot(d1);
  const double e = d2.dot(d2);
  const double f = d2.dot(r);
  constexpr double kTiny = 1e-18;  // m²: a segment shorter than 1 nm is a point
  double s = 0.0;
  double t = 0.0;
  if (a <= kTiny && e <= kTiny) {
    // Both segments are points.
  } else if (a <= kTiny) {
    t = Clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = Clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // = |d1 × d2|² ≥ 0
      // Relative test: lines within ~1e-12 rad of parallel are treated as
      // parallel; the clamped recomputation below stays exact either way.
      s = denom > 1e-24 * a * e ? Clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = Clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = Clamp01((b - c) / a);
      }
    }
  }
  const Vec3 cp = p0 + s * d1;
  const Vec3 cq = q0 + t * d2;
  return {(cp - cq).norm(), s, t};
}

double PointSegmentDistance(const Vec3& p, const Vec3& q0, const Vec3& q1) {
  const Vec3 d = q1 - q0;
  const double len2 = d.dot(d);
  const double t = len2 > 0.0 ? Clamp01((p - q0).dot(d) / len2) : 0.0;
  return (p - (q0 + t * d)).norm();
}

}  // namespace swarmsim::geometry
