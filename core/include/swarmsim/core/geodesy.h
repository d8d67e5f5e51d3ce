// WGS84 <-> the local ENU frame of a scenario: the one geodetic conversion of
// the project (GeographicLib's LocalCartesian on the WGS84 ellipsoid).
//
// The simulated world is flat: the tangent plane at the origin. A geodetic
// point (lat, lon, h) maps to the ENU x, y of its foot at the origin's height
// h0 (exactly GeographicLib's LocalCartesian east and north of (lat, lon, h0)),
// and to z = h - h0. So a building and a waypoint at the same latitude and
// longitude land on the same x, y whatever their heights, and heights stay
// heights above the origin (the Earth's curvature, a 2 m drop at 5 km, is not
// modelled).
#pragma once

#include <memory>

#include "swarmsim/core/vec.h"

namespace swarmsim::geodesy {

/// A WGS84 point.
struct GeoPoint {
  double lat_deg = 0;  ///< latitude [deg], [-90, 90]
  double lon_deg = 0;  ///< longitude [deg], [-180, 180]
  double alt_m = 0;    ///< height above the ellipsoid [m]
};

/// The local ENU frame around a WGS84 origin. Immutable; copyable.
class LocalFrame {
 public:
  /// The frame with its origin at `origin` (finite; |lat| <= 90). Throws
  /// std::invalid_argument "origin: ..." otherwise.
  explicit LocalFrame(const GeoPoint& origin);
  ~LocalFrame();
  LocalFrame(const LocalFrame&);
  LocalFrame& operator=(const LocalFrame&);

  /// The origin.
  const GeoPoint& origin() const { return origin_; }

  /// ENU [m] of `p`: x, y of its foot at the origin's height, z = p.alt_m - origin.alt_m.
  Vec3 ToEnu(const GeoPoint& p) const;
  /// ENU x, y [m] of the point at (lat_deg, lon_deg).
  Vec2 ToEnuXy(double lat_deg, double lon_deg) const;
  /// The geodetic point of ENU `enu` [m], the inverse of ToEnu (to well under a
  /// millimetre within 100 km of the origin).
  GeoPoint ToGeo(const Vec3& enu) const;

 private:
  struct Impl;
  GeoPoint origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsim::geodesy
