// A MUSCOP mission: the user's waypoints in local ENU metres, from the scenario
// or from a QGroundControl `QGC WPL 110` file, and each UAV's own copy of it
// shifted by its formation offset (thesis §6.1).
#pragma once

#include <string>
#include <vector>

#include "swarmsim/core/geodesy.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::muscop {

/// The user's mission: waypoints visited in order, the last one is where the swarm lands.
struct Mission {
  std::vector<Vec3> waypoints_m;  ///< formation-centre waypoints, ENU [m]; z above the origin
};

/// Bounds of a waypoint, in the scenario (`waypoints[]`) and in a mission file alike:
/// altitude above the origin [m], latitude and longitude [deg].
constexpr double kMinAltitudeM = -1e4, kMaxAltitudeM = 1e5;
constexpr double kMaxLatitudeDeg = 90.0, kMaxLongitudeDeg = 180.0;

/// A WGS84 waypoint in the scenario's ENU frame (swarmsim/core/geodesy.h: x, y on the
/// ellipsoid, up = `alt_rel_m` above the origin).
Vec3 WaypointEnu(const geodesy::LocalFrame& frame, double lat_deg, double lon_deg,
                 double alt_rel_m);

/// Parses a `QGC WPL 110` file's text: NAV_WAYPOINT (16) and TAKEOFF (22) items become
/// waypoints (a take-off item with lat = lon = 0 is placed at the previous waypoint or, first,
/// skipped); LAND (21) adds its point (or repeats the last) and ends the mission; RTL (20)
/// ends it. Item 0 (the home position) is skipped. Altitudes are relative (frame 3).
/// Throws std::invalid_argument "line N: KEY: what is wrong" on a malformed file, an
/// unsupported command or a position out of the bounds above ("line N: altitude: 1e+300 m
/// is out of range [-10000, 1e+05]"; KEY is a column, or (header), (item) for the line as a
/// whole, (mission) for the whole file), "SOURCE:N: KEY: what is wrong" when `source` (the
/// file's name) is given.
Mission ParseQgcWpl(const std::string& text, const geodesy::LocalFrame& frame,
                    const std::string& source = "");

/// One UAV's waypoints: every mission waypoint plus the UAV's formation offset `slot_m`
/// (ENU [m]; its z is added too, normally 0).
std::vector<Vec3> OwnWaypoints(const Mission& mission, const Vec3& slot_m);

}  // namespace swarmsim::muscop
