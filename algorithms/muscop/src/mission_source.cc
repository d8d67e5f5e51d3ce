#include "swarmsim/muscop/mission_source.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarmsim::muscop {

namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw MissionError("mission_file", "cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

MissionError::MissionError(std::string key, std::string problem)
    : std::runtime_error("muscop: " + key + ": " + problem),
      key_(std::move(key)),
      problem_(std::move(problem)) {}

Mission MakeMission(const MuscopParams& params, const geodesy::LocalFrame& frame) {
  const std::string& file = params.mission_file;
  if (!file.empty() && !params.waypoints.empty())
    throw MissionError("mission_file", "give either `waypoints` or `mission_file`, not both");
  if (!file.empty()) {
    try {
      return ParseQgcWpl(ReadText(file), frame, file);
    } catch (const std::invalid_argument& e) {
      throw MissionError("mission_file", e.what());
    }
  }
  if (params.waypoints.empty())
    throw MissionError("waypoints", "the mission is empty: give `waypoints` or `mission_file`");
  Mission mission;
  for (const WaypointParams& w : params.waypoints) {
    mission.waypoints_m.push_back(params.waypoint_frame == WaypointFrame::kWgs84
                                      ? WaypointEnu(frame, w.lat_deg, w.lon_deg, w.alt_m)
                                      : Vec3(w.east_m, w.north_m, w.up_m));
  }
  return mission;
}

}  // namespace swarmsim::muscop
