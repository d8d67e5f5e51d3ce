#include "swarmsim/muscop/mission.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "swarmsim/core/schema.h"

namespace swarmsim::muscop {

Vec3 WaypointEnu(const geodesy::LocalFrame& frame, double lat_deg, double lon_deg,
                 double alt_rel_m) {
  const Vec2 xy = frame.ToEnuXy(lat_deg, lon_deg);
  return Vec3(xy.x(), xy.y(), alt_rel_m);
}

namespace {

// "v unit is out of range [lo, hi]" if `v` is outside [lo, hi] (or NaN), else "".
std::string OutOfRange(double v, const char* unit, double lo, double hi) {
  if (v >= lo && v <= hi) return "";
  return params::ShortestText(v) + unit + " is out of range [" + params::ShortestText(lo) + ", " +
         params::ShortestText(hi) + "]";
}

}  // namespace

Mission ParseQgcWpl(const std::string& text, const geodesy::LocalFrame& frame,
                    const std::string& source) {
  std::istringstream lines(text);
  std::string line;
  int n = 0;
  // Throws "SOURCE:LINE: KEY: WHAT" ("line LINE: KEY: WHAT" without a source).
  auto fail = [&](const std::string& key, const std::string& what) {
    const std::string where =
        source.empty() ? "line " + std::to_string(n) : source + ":" + std::to_string(n);
    throw std::invalid_argument(where + ": " + key + ": " + what);
  };
  Mission mission;
  bool ended = false;
  while (std::getline(lines, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1) {
      if (line.rfind("QGC WPL 110", 0) != 0) fail("(header)", "expected 'QGC WPL 110'");
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream cells(line);
    double v[12];
    for (double& x : v) {
      if (!(cells >> x)) fail("(item)", "expected 12 tab-separated numbers");
    }
    // The item number and the command are integers (read as numbers like the rest).
    if (!(std::fabs(v[0]) < 1e9) || !(std::fabs(v[3]) < 1e9)) {
      fail("(item)", "item number or command out of range (at most 9 digits)");
    }
    const int index = static_cast<int>(v[0]);
    const int command = static_cast<int>(v[3]);
    const double lat = v[8], lon = v[9], alt = v[10];
    if (index == 0) continue;  // home position
    if (ended) fail("(item)", "item after LAND/RTL");
    const std::pair<const char*, std::string> checks[] = {
        {"latitude", OutOfRange(lat, " deg", -kMaxLatitudeDeg, kMaxLatitudeDeg)},
        {"longitude", OutOfRange(lon, " deg", -kMaxLongitudeDeg, kMaxLongitudeDeg)},
        {"altitude", OutOfRange(alt, " m", kMinAltitudeM, kMaxAltitudeM)}};
    for (const auto& [key, problem] : checks) {
      if (!problem.empty()) fail(key, problem);
    }
    switch (command) {
      case 16:  // NAV_WAYPOINT
        mission.waypoints_m.push_back(WaypointEnu(frame, lat, lon, alt));
        break;
      case 22:  // NAV_TAKEOFF: a waypoint above the take-off point
        if (lat == 0 && lon == 0) {
          if (!mission.waypoints_m.empty())
            mission.waypoints_m.push_back(
                {mission.waypoints_m.back()[0], mission.waypoints_m.back()[1], alt});
        } else {
          mission.waypoints_m.push_back(WaypointEnu(frame, lat, lon, alt));
        }
        break;
      case 21:  // NAV_LAND
        if (!(lat == 0 && lon == 0)) {
          Vec3 p = WaypointEnu(frame, lat, lon, alt);
          if (!mission.waypoints_m.empty())
            p[2] = mission.waypoints_m.back()[2];  // land from cruise altitude
          mission.waypoints_m.push_back(p);
        }
        ended = true;
        break;
      case 20:  // NAV_RETURN_TO_LAUNCH
        ended = true;
        break;
      default:
        fail("command", std::to_string(command) +
                            " is not supported, allowed: 16 NAV_WAYPOINT, 20 RTL, 21 LAND, "
                            "22 TAKEOFF");
    }
  }
  if (n == 0) {
    n = 1;
    fail("(header)", "the file is empty, expected 'QGC WPL 110'");
  }
  if (mission.waypoints_m.empty())
    throw std::invalid_argument((source.empty() ? "" : source + ": ") +
                                "(mission): no waypoint in the mission");
  return mission;
}

std::vector<Vec3> OwnWaypoints(const Mission& mission, const Vec3& slot_m) {
  std::vector<Vec3> own;
  own.reserve(mission.waypoints_m.size());
  for (const Vec3& w : mission.waypoints_m) own.push_back(w + slot_m);
  return own;
}

}  // namespace swarmsim::muscop
