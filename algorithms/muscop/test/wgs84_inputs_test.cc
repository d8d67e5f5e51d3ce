// The two WGS84 inputs of a scenario agree: a GeoJSON building (world.buildings with
// buildings_wgs84) and a QGroundControl waypoint (muscop mission_file) at the same
// latitude and longitude land on the same ENU x, y, whatever their heights, because
// both readers place them through the one conversion of swarmsim/core/geodesy.h.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "swarmsim/muscop/mission_source.h"
#include "swarmsim/world/world.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

// The scenario origin (the default test field near Valencia) 60 m above the ellipsoid,
// and a point about 5 km to its north-east: +0.031844 deg of latitude is 3535 m north,
// +0.041094 deg of longitude 3535 m east.
const world::OriginParams kOrigin{39.4823, -0.3464, 60.0};
const char* kLat = "39.514144";
const char* kLon = "-0.305306";

std::string WriteFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(::testing::TempDir()) / "muscop_wgs84_inputs_test";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// The area centroid of a simple polygon [m].
Vec2 Centroid(const std::vector<Vec2>& polygon) {
  double area2 = 0;
  Vec2 sum = Vec2::Zero();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    area2 += cross;
    sum += (a + b) * cross;
  }
  return sum / (3 * area2);
}

TEST(Wgs84Inputs, AQgcWaypointLandsOnTheCentreOfABuildingAtItsLatLon) {
  // A 0.0004 deg square footprint (about 34 m east-west, 44 m north-south) centred on the
  // point, given as [lon, lat] in a GeoJSON file as a WGS84 scenario would give it.
  const double lat = std::stod(kLat), lon = std::stod(kLon), d = 0.0002;
  std::string ring;
  const std::pair<double, double> corners[] = {{-d, -d}, {d, -d}, {d, d}, {-d, d}, {-d, -d}};
  for (const auto& [dlon, dlat] : corners) {
    char vertex[64];
    std::snprintf(vertex, sizeof vertex, "%s[%.6f, %.6f]", ring.empty() ? "" : ", ", lon + dlon,
                  lat + dlat);
    ring += vertex;
  }
  world::WorldParams world_params;
  world_params.buildings =
      WriteFile("block.geojson", R"({"type": "FeatureCollection", "features": [{"type": "Feature",
        "properties": {"height": 25}, "geometry": {"type": "Polygon", "coordinates": [[)" +
                                     ring + "]]}}]}");
  world_params.buildings_wgs84 = true;
  const world::World w = world::LoadWorld(world_params, kOrigin);
  ASSERT_EQ(w.buildings.size(), 1u);
  ASSERT_EQ(w.buildings[0].footprint_m.size(), 4u);

  // The same point as a NAV_WAYPOINT 40 m above the origin (relative altitude, frame 3),
  // after the home item, read as the MUSCOP host reads its mission_file.
  muscop::MuscopParams muscop_params;
  muscop_params.mission_file = WriteFile(
      "mission.waypoints", std::string("QGC WPL 110\n") +
                               "0\t1\t0\t16\t0\t0\t0\t0\t39.4823\t-0.3464\t60\t1\n" +
                               "1\t0\t3\t16\t0\t0\t0\t0\t" + kLat + "\t" + kLon + "\t40\t1\n");
  const muscop::Mission mission =
      muscop::MakeMission(muscop_params, geodesy::LocalFrame(kOrigin.point()));
  ASSERT_EQ(mission.waypoints_m.size(), 1u);
  const Vec3 waypoint = mission.waypoints_m[0];

  const Vec2 centre = Centroid(w.buildings[0].footprint_m);
  EXPECT_NEAR(waypoint.x(), centre.x(), 1e-3);
  EXPECT_NEAR(waypoint.y(), centre.y(), 1e-3);
  EXPECT_EQ(waypoint.z(), 40.0);
  // The point is where it was meant to be: 5 km north-east of the origin.
  EXPECT_NEAR(centre.norm(), 5000.0, 10.0);
  EXPECT_NEAR(centre.x(), centre.y(), 10.0);
}

}  // namespace
}  // namespace swarmsim
