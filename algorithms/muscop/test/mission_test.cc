#include "swarmsim/muscop/mission.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace swarmsim::muscop {
namespace {

const geodesy::LocalFrame kValencia({39.4823, -0.3464, 0.0});

TEST(Mission, WaypointEnuMatchesTheMetresPerDegreeAtTheOrigin) {
  // At 39.48 deg (WGS84): 1 deg of latitude = pi/180 a(1-e2)/w^3 = 111 024 m, 1 deg of
  // longitude = pi/180 a cos(lat)/w = 86 035 m, w = sqrt(1 - e2 sin^2(lat)).
  const Vec3 p = WaypointEnu(kValencia, 39.4823 + 0.001, -0.3464 + 0.001, 30.0);
  EXPECT_NEAR(p[0], 86.035, 0.01);
  EXPECT_NEAR(p[1], 111.024, 0.05);
  EXPECT_EQ(p[2], 30.0);
}

TEST(Mission, ParsesAQgcFileWithTakeoffWaypointsAndLand) {
  const std::string text =
      "QGC WPL 110\n"
      "0\t1\t0\t16\t0\t0\t0\t0\t39.4823\t-0.3464\t0\t1\n"
      "1\t0\t3\t22\t0\t0\t0\t0\t0\t0\t30\t1\n"
      "2\t0\t3\t16\t0\t0\t0\t0\t39.4823\t-0.3464\t30\t1\n"
      "3\t0\t3\t16\t0\t0\t0\t0\t39.4833\t-0.3464\t30\t1\r\n"
      "4\t0\t3\t21\t0\t0\t0\t0\t39.4843\t-0.3464\t0\t1\n";
  const Mission m = ParseQgcWpl(text, kValencia);
  ASSERT_EQ(m.waypoints_m.size(), 3u);  // the first take-off has no point before it
  EXPECT_NEAR(m.waypoints_m[0][1], 0.0, 1e-9);
  EXPECT_NEAR(m.waypoints_m[1][1], 111.024, 0.05);
  EXPECT_NEAR(m.waypoints_m[2][1], 222.048, 0.1);
  EXPECT_EQ(m.waypoints_m[2][2], 30.0);  // lands from the cruise altitude
}

TEST(Mission, RejectsUnsupportedCommandsWithTheLine) {
  const std::string text = "QGC WPL 110\n1\t0\t3\t178\t0\t0\t0\t0\t0\t0\t0\t1\n";
  try {
    ParseQgcWpl(text, kValencia);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(
        e.what(),
        "line 2: command: 178 is not supported, allowed: 16 NAV_WAYPOINT, 20 RTL, 21 LAND, 22 TAKEOFF");
  }
  EXPECT_THROW(ParseQgcWpl("QGC WPL 120\n", kValencia), std::invalid_argument);
}

// The error of parsing a file whose item 1 is a waypoint at (lat, lon, alt).
std::string ErrorOfWaypoint(const std::string& lat, const std::string& lon, const std::string& alt) {
  const std::string text =
      "QGC WPL 110\n1\t0\t3\t16\t0\t0\t0\t0\t" + lat + "\t" + lon + "\t" + alt + "\t1\n";
  try {
    ParseQgcWpl(text, kValencia, "m.waypoints");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Mission, QgcPositionsHaveTheBoundsOfScenarioWaypoints) {
  EXPECT_EQ(ErrorOfWaypoint("39.48", "-0.34", "1e300"),
            "m.waypoints:2: altitude: 1e+300 m is out of range [-10000, 1e+05]");
  EXPECT_EQ(ErrorOfWaypoint("39.48", "-0.34", "-1e6"),
            "m.waypoints:2: altitude: -1e+06 m is out of range [-10000, 1e+05]");
  EXPECT_EQ(ErrorOfWaypoint("91", "-0.34", "30"),
            "m.waypoints:2: latitude: 91 deg is out of range [-90, 90]");
  EXPECT_EQ(ErrorOfWaypoint("39.48", "-180.5", "30"),
            "m.waypoints:2: longitude: -180.5 deg is out of range [-180, 180]");
  EXPECT_EQ(ErrorOfWaypoint("39.48", "-0.34", "100000"), "(no error)");
}

TEST(Mission, RejectsAnItemNumberBeyondAnInteger) {
  const std::string text = "QGC WPL 110\n22222222222220\t0\t3\t16\t0\t0\t0\t0\t39.48\t-0.34\t30\t1\n";
  EXPECT_THAT([&] { ParseQgcWpl(text, kValencia, "m.waypoints"); },
              testing::ThrowsMessage<std::invalid_argument>(testing::StrEq(
                  "m.waypoints:2: (item): item number or command out of range (at most 9 digits)")));
}

// Every rejection reads FILE:LINE: KEY: PROBLEM, the key a column or the part of the file.
TEST(Mission, RejectionsNameTheLineAndTheKey) {
  const auto error = [](const std::string& text) {
    try {
      ParseQgcWpl(text, kValencia, "m.waypoints");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error(""), "m.waypoints:1: (header): the file is empty, expected 'QGC WPL 110'");
  EXPECT_EQ(error("QGC WPL 120\n"), "m.waypoints:1: (header): expected 'QGC WPL 110'");
  EXPECT_EQ(error("QGC WPL 110\n1\t0\t3\t16\n"),
            "m.waypoints:2: (item): expected 12 tab-separated numbers");
  EXPECT_EQ(error("QGC WPL 110\n1\t0\t3\t20\t0\t0\t0\t0\t0\t0\t0\t1\n"
                  "2\t0\t3\t16\t0\t0\t0\t0\t39.48\t-0.34\t30\t1\n"),
            "m.waypoints:3: (item): item after LAND/RTL");
  EXPECT_EQ(error("QGC WPL 110\n"), "m.waypoints: (mission): no waypoint in the mission");
}

TEST(Mission, OwnWaypointsAddTheFormationOffset) {
  Mission m;
  m.waypoints_m = {{0, 0, 30}, {100, 0, 30}};
  const auto own = OwnWaypoints(m, {0, -50, 0});
  EXPECT_EQ(own[1][0], 100.0);
  EXPECT_EQ(own[1][1], -50.0);
  EXPECT_EQ(own[1][2], 30.0);
}

}  // namespace
}  // namespace swarmsim::muscop
