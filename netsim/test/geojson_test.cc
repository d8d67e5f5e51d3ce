#include "swarmsim/netsim/geojson.h"

#include <gtest/gtest.h>

namespace swarmsim::netsim {
namespace {

TEST(GeoJson, LocalCoordinatesHeightAndLevels) {
  const std::string text = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"height": "12.5 m"},
     "geometry": {"type": "Polygon", "coordinates": [[[0,0],[10,0],[10,10],[0,10],[0,0]]]}},
    {"type": "Feature", "properties": {"building:levels": 4},
     "geometry": {"type": "MultiPolygon", "coordinates": [[[[20,0],[30,0],[30,5],[20,0]]]]}}]})";
  const auto b = ParseGeoJsonBuildings(text, "city.geojson");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].footprint.size(), 4u);  // closing vertex dropped
  EXPECT_DOUBLE_EQ(b[0].height_m, 12.5);
  EXPECT_DOUBLE_EQ(b[1].height_m, 12.0);  // 4 levels * 3 m
}

TEST(GeoJson, Wgs84AroundTheOrigin) {
  // 0.001 deg of latitude is 111.32 m; of longitude at 39.5 deg, 85.9 m.
  const Vec2 p = Wgs84ToLocal(39.501, -0.399, 39.5, -0.4);
  EXPECT_NEAR(p.y, 111.32, 0.01);
  EXPECT_NEAR(p.x, 111.32 * std::cos(39.5 * M_PI / 180), 0.01);
}

TEST(GeoJson, MissingHeightIsAnErrorWithItsLocation) {
  const std::string text = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {},
     "geometry": {"type": "Polygon", "coordinates": [[[0,0],[10,0],[10,10]]]}}]})";
  try {
    ParseGeoJsonBuildings(text, "city.geojson");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "city.geojson: features[0]: no height or building:levels and no default height");
  }
  GeoJsonOptions o;
  o.default_height_m = 8;
  EXPECT_DOUBLE_EQ(ParseGeoJsonBuildings(text, "x", o)[0].height_m, 8.0);
}

}  // namespace
}  // namespace swarmsim::netsim
