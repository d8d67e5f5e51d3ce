#include "swarmsim/world/geojson.h"

#include <gtest/gtest.h>

#include <fstream>

namespace swarmsim::world {
namespace {

TEST(GeoJson, LocalCoordinatesHeightAndLevels) {
  const std::string text = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"height": "12.5 m"},
     "geometry": {"type": "Polygon", "coordinates": [[[0,0],[10,0],[10,10],[0,10],[0,0]]]}},
    {"type": "Feature", "properties": {"building:levels": 4},
     "geometry": {"type": "MultiPolygon", "coordinates": [[[[20,0],[30,0],[30,5],[20,0]]]]}}]})";
  const auto b = ParseGeoJsonBuildings(text, "city.geojson");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].footprint_m.size(), 4u);  // closing vertex dropped
  EXPECT_DOUBLE_EQ(b[0].height_m, 12.5);
  EXPECT_DOUBLE_EQ(b[1].height_m, 12.0);  // 4 levels * 3 m
}

TEST(GeoJson, Wgs84OnTheEllipsoidAroundTheOrigin) {
  // At 39.5 deg on WGS84, 0.001 deg of latitude spans M * 0.001 deg = 111.025 m (M, the
  // meridian radius of curvature) and 0.001 deg of longitude N cos(lat) * 0.001 deg =
  // 86.013 m; a sphere of the equatorial radius would give 111.319 m and 85.88 m.
  const std::string text = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"height": 3},
     "geometry": {"type": "Polygon", "coordinates": [[[-0.4,39.5],[-0.399,39.5],[-0.399,39.501]]]}}]})";
  GeoJsonOptions o;
  o.frame = geodesy::LocalFrame({39.5, -0.4, 0.0});
  const auto b = ParseGeoJsonBuildings(text, "city.geojson", o);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].footprint_m[0].norm(), 0.0, 1e-9);
  EXPECT_NEAR(b[0].footprint_m[1].x(), 86.013, 0.002);
  EXPECT_NEAR(b[0].footprint_m[2].y(), 111.025, 0.002);
}

TEST(GeoJson, APolygonWithoutCoordinatesIsAnError) {
  try {
    ParseGeoJsonBuildings(R"({"type": "FeatureCollection", "features": [
      {"type": "Feature", "properties": {"height": 3}, "geometry": {"type": "Polygon"}}]})",
                          "city.geojson");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "city.geojson: features[0]: geometry 'Polygon' without a coordinates array");
  }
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
  BuildingHeightCounts counts;
  EXPECT_DOUBLE_EQ(ParseGeoJsonBuildings(text, "x", o, &counts)[0].height_m, 8.0);
  EXPECT_EQ(counts.from_default, 1);
  EXPECT_EQ(counts.total(), 1);
}

std::string ErrorOf(const std::string& text, const GeoJsonOptions& options = {}) {
  try {
    ParseGeoJsonBuildings(text, "city.geojson", options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHead = R"({"type": "FeatureCollection", "features": [)";

TEST(GeoJson, EveryErrorNamesTheFileTheFeatureAndTheKey) {
  EXPECT_EQ(ErrorOf(kHead + R"({"properties": {"height": 3}, "geometry": {"type": 5}}]})"),
            "city.geojson: features[0]: geometry.type: missing or not a string");
  EXPECT_EQ(ErrorOf(kHead + R"(7]})"), "city.geojson: features[0]: expected an object, got number");
  EXPECT_EQ(ErrorOf(R"({"type": 5, "features": []})"),
            "city.geojson: (document): expected a FeatureCollection with a features array");
  EXPECT_EQ(ErrorOf(kHead + R"({"properties": {"height": 3}, "geometry": {"type": "Polygon",
    "coordinates": [[[0, 0], [1, 0], ["a", 1]]]}}]})"),
            "city.geojson: features[0]: a coordinate is not [x, y]");
  GeoJsonOptions wgs84;
  wgs84.frame = geodesy::LocalFrame({39.5, -0.4, 0.0});
  EXPECT_EQ(ErrorOf(kHead + R"({"properties": {"height": 3}, "geometry": {"type": "Polygon",
    "coordinates": [[[0, 0], [1, 0], [1, 91]]]}}]})",
                    wgs84),
            "city.geojson: features[0]: a coordinate is not [lon, lat] in degrees");
}

TEST(GeoJson, JsonErrorsGiveLineAndColumn) {
  EXPECT_EQ(ErrorOf(kHead + "\n  {\"type\": x}]}"),
            "city.geojson:2:12: not valid JSON: syntax error while parsing value - invalid "
            "literal; last read: '\"type\": x'");
  EXPECT_EQ(ErrorOf(kHead + "\n {\"properties\": {\"height\": 1e999}}]}"),
            "city.geojson:2:28: not valid JSON: number overflow parsing '1e999'");
}

TEST(GeoJson, OnlyRegularFilesOfBoundedSizeAreRead) {
  try {
    LoadGeoJsonBuildings("/dev/zero");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: cannot open (not a regular file)");
  }
}

}  // namespace
}  // namespace swarmsim::world
