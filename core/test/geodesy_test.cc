#include "swarmsim/core/geodesy.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmsim::geodesy {
namespace {

// An independent reference, not through GeographicLib: WGS84 geodetic -> ECEF in
// closed form and ECEF -> ENU by the rotation to the origin's east, north, up (the
// textbook formulas, e.g. Hofmann-Wellenhof et al., GNSS, §5.6; IOGP Guidance Note 7-2,
// methods 9602 and 9837).
Vec3 ReferenceEcef(const GeoPoint& g) {
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const double lat = g.lat_deg * M_PI / 180, lon = g.lon_deg * M_PI / 180;
  const double n = a / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
  return Vec3((n + g.alt_m) * std::cos(lat) * std::cos(lon),
              (n + g.alt_m) * std::cos(lat) * std::sin(lon),
              (n * (1 - e2) + g.alt_m) * std::sin(lat));
}

Vec3 ReferenceEnu(const GeoPoint& o, const GeoPoint& p) {
  const Vec3 d = ReferenceEcef(p) - ReferenceEcef(o);
  const double lat0 = o.lat_deg * M_PI / 180, lon0 = o.lon_deg * M_PI / 180;
  return Vec3(-std::sin(lon0) * d.x() + std::cos(lon0) * d.y(),
              -std::sin(lat0) * std::cos(lon0) * d.x() - std::sin(lat0) * std::sin(lon0) * d.y() +
                  std::cos(lat0) * d.z(),
              std::cos(lat0) * std::cos(lon0) * d.x() + std::cos(lat0) * std::sin(lon0) * d.y() +
                  std::sin(lat0) * d.z());
}

// The worked examples of IOGP Guidance Note 7-2 (Coordinate Conversions and
// Transformations), methods 9602 (geographic/geocentric) and 9837 (geographic/topocentric)
// on WGS84: the point 53°48'33.820"N 2°07'46.380"E, h = 73 m, and the topocentric origin
// 55°N 5°E, h = 200 m.
const GeoPoint kIogpPoint{53 + 48 / 60.0 + 33.820 / 3600, 2 + 7 / 60.0 + 46.380 / 3600, 73.0};
const GeoPoint kIogpOrigin{55.0, 5.0, 200.0};

TEST(Reference, ReproducesThePublishedGeocentricAndTopocentricExamples) {
  // Published to the millimetre.
  const Vec3 ecef = ReferenceEcef(kIogpPoint);
  EXPECT_NEAR(ecef.x(), 3771793.968, 1e-3);
  EXPECT_NEAR(ecef.y(), 140253.342, 1e-3);
  EXPECT_NEAR(ecef.z(), 5124304.349, 1e-3);
  const Vec3 enu = ReferenceEnu(kIogpOrigin, kIogpPoint);
  EXPECT_NEAR(enu.x(), -189013.869, 1e-3);
  EXPECT_NEAR(enu.y(), -128642.040, 1e-3);
  EXPECT_NEAR(enu.z(), -4220.171, 1e-3);
}

TEST(LocalFrame, PlacesThePublishedExampleAtTheEnuOfItsFoot) {
  // The flat world: x, y are the topocentric east and north of the point moved to the
  // origin's height (the published E, N are of the point at its own 73 m: 4.5 m away,
  // 230 km out, where the two normals differ by 2 deg); z is the height difference.
  const LocalFrame frame(kIogpOrigin);
  const Vec3 enu = frame.ToEnu(kIogpPoint);
  const Vec3 foot =
      ReferenceEnu(kIogpOrigin, {kIogpPoint.lat_deg, kIogpPoint.lon_deg, kIogpOrigin.alt_m});
  EXPECT_NEAR(enu.x(), foot.x(), 1e-3);
  EXPECT_NEAR(enu.y(), foot.y(), 1e-3);
  EXPECT_DOUBLE_EQ(enu.z(), 73.0 - 200.0);
  EXPECT_GT((enu.head<2>() - Vec2(-189013.869, -128642.040)).norm(), 4.0);
}

// A point `distance_m` from the origin along `bearing_deg` on the tangent plane's
// scale, in degrees (good enough to place test points about that far away).
GeoPoint Offset(const GeoPoint& o, double distance_m, double bearing_deg) {
  const double r = 6371000.0, b = bearing_deg * M_PI / 180;
  return {
      o.lat_deg + distance_m * std::cos(b) / r * 180 / M_PI,
      o.lon_deg + distance_m * std::sin(b) / (r * std::cos(o.lat_deg * M_PI / 180)) * 180 / M_PI,
      o.alt_m};
}

class LocalFrameTest : public ::testing::TestWithParam<GeoPoint> {};

TEST_P(LocalFrameTest, MatchesTheReferenceWithinAMillimetreAt50Km) {
  const GeoPoint origin = GetParam();
  const LocalFrame frame(origin);
  for (double bearing : {0.0, 45.0, 90.0, 135.0, 200.0, 300.0}) {
    const GeoPoint p = Offset(origin, 50000.0, bearing);
    const Vec3 ref = ReferenceEnu(origin, p);  // same height: ref is the foot
    const Vec3 enu = frame.ToEnu(p);
    EXPECT_NEAR(enu.x(), ref.x(), 1e-3) << bearing;
    EXPECT_NEAR(enu.y(), ref.y(), 1e-3) << bearing;
    EXPECT_NEAR(std::hypot(ref.x(), ref.y()), 50000.0, 500.0);  // about 50 km away
    // The flat world: heights are heights above the origin, without the curvature drop.
    EXPECT_EQ(enu.z(), 0.0);
    EXPECT_LT(ref.z(), -150.0);  // the reference foot lies ~196 m below the tangent plane
  }
}

TEST_P(LocalFrameTest, HeightsAreKeptAndXyDoNotDependOnThem) {
  const GeoPoint origin = GetParam();
  const LocalFrame frame(origin);
  GeoPoint p = Offset(origin, 5000.0, 30.0);
  const Vec3 low = frame.ToEnu(p);
  p.alt_m += 120.0;
  const Vec3 high = frame.ToEnu(p);
  EXPECT_EQ(low.head<2>(), high.head<2>());
  EXPECT_DOUBLE_EQ(high.z() - low.z(), 120.0);
  EXPECT_EQ(frame.ToEnuXy(p.lat_deg, p.lon_deg), high.head<2>());
}

TEST_P(LocalFrameTest, ToGeoInvertsToEnu) {
  const LocalFrame frame(GetParam());
  for (const Vec3& enu : {Vec3(0, 0, 0), Vec3(1234.5, -678.9, 30), Vec3(-50000, 80000, -12)}) {
    const Vec3 back = frame.ToEnu(frame.ToGeo(enu));
    EXPECT_NEAR((back - enu).norm(), 0.0, 1e-4) << enu.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Origins, LocalFrameTest,
                         ::testing::Values(GeoPoint{39.4823, -0.3464, 0.0},  // Valencia
                                           GeoPoint{-33.9, 151.2, 58.0},     // Sydney
                                           GeoPoint{64.1, -21.9, 20.0},      // Reykjavik
                                           GeoPoint{0.0, 0.0, 0.0}));

TEST(LocalFrame, RejectsAnImpossibleOrigin) {
  EXPECT_THROW(LocalFrame({91.0, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(LocalFrame({NAN, 0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim::geodesy
