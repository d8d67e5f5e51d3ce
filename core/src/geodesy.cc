#include "swarmsim/core/geodesy.h"

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <stdexcept>

namespace swarmsim::geodesy {

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian cartesian;
};

LocalFrame::LocalFrame(const GeoPoint& origin) : origin_(origin) {
  if (!std::isfinite(origin.lat_deg) || std::abs(origin.lat_deg) > 90.0 ||
      !std::isfinite(origin.lon_deg) || !std::isfinite(origin.alt_m)) {
    throw std::invalid_argument(
        "origin: latitude must be in [-90, 90] deg and longitude and altitude finite");
  }
  impl_ = std::make_unique<Impl>(
      Impl{GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, origin.alt_m)});
}

LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(const LocalFrame& other)
    : origin_(other.origin_), impl_(std::make_unique<Impl>(*other.impl_)) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  origin_ = other.origin_;
  impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

Vec2 LocalFrame::ToEnuXy(double lat_deg, double lon_deg) const {
  double x, y, z;
  impl_->cartesian.Forward(lat_deg, lon_deg, origin_.alt_m, x, y, z);
  return Vec2(x, y);
}

Vec3 LocalFrame::ToEnu(const GeoPoint& p) const {
  const Vec2 xy = ToEnuXy(p.lat_deg, p.lon_deg);
  return Vec3(xy.x(), xy.y(), p.alt_m - origin_.alt_m);
}

GeoPoint LocalFrame::ToGeo(const Vec3& enu) const {
  // The foot at the origin's height lies below the tangent plane by the curvature
  // drop; find the plane z of that foot by fixed-point iteration (the height
  // error shrinks by about |x|/R per step).
  double z = 0, lat = 0, lon = 0, h = 0;
  for (int i = 0; i < 8; ++i) {
    impl_->cartesian.Reverse(enu.x(), enu.y(), z, lat, lon, h);
    const double dh = h - origin_.alt_m;
    if (std::abs(dh) < 1e-9) break;
    z -= dh;
  }
  // Reverse at the foot keeps x, y; its horizontal error is far below 1 mm.
  return GeoPoint{lat, lon, origin_.alt_m + enu.z()};
}

}  // namespace swarmsim::geodesy
