#include "swarmsim/takeoff/flight_path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "swarmsim/geometry/planning_input.h"

namespace swarmsim::takeoff {

FlightPath MakeFlightPath(const Vec3& ground, const Vec3& slot, const PathParams& p) {
  geometry::CheckLength(p.sa1_height_m, "takeoff: sa1_height_m", "height", true);
  geometry::CheckLength(p.sa2_below_slot_m, "takeoff: sa2_below_slot_m", "distance", true);
  geometry::CheckPosition(ground, "takeoff: ground");
  geometry::CheckPosition(slot, "takeoff: slot");
  const double sa1 = ground.z() + p.sa1_height_m;
  const double sa2 = slot.z() - p.sa2_below_slot_m;
  if (sa2 < sa1) {
    throw std::invalid_argument(
        "takeoff: slot at z = " + std::to_string(slot.z()) +
        " m is too low for a ground position at z = " + std::to_string(ground.z()) +
        " m: need slot z >= ground z + sa1_height_m + sa2_below_slot_m");
  }
  return {{ground, Vec3(ground.x(), ground.y(), sa1), Vec3(slot.x(), slot.y(), sa2), slot}};
}

std::vector<FlightPath> MakeFlightPaths(std::span<const Vec3> ground, std::span<const Vec3> air,
                                        std::span<const int> slot_of_uav,
                                        const PathParams& params) {
  if (ground.size() != air.size() || ground.size() != slot_of_uav.size()) {
    throw std::invalid_argument("takeoff: " + std::to_string(ground.size()) +
                                " ground positions, " + std::to_string(air.size()) + " slots and " +
                                std::to_string(slot_of_uav.size()) +
                                " assignments; the counts must be equal");
  }
  geometry::CheckPositions(ground, "ground");
  geometry::CheckPositions(air, "air");
  std::vector<FlightPath> paths;
  paths.reserve(ground.size());
  for (std::size_t i = 0; i < ground.size(); ++i) {
    const int s = slot_of_uav[i];
    if (s < 0 || static_cast<std::size_t>(s) >= air.size()) {
      throw std::invalid_argument("takeoff: UAV " + std::to_string(i) + " is assigned slot " +
                                  std::to_string(s) + ", which does not exist");
    }
    paths.push_back(MakeFlightPath(ground[i], air[s], params));
  }
  return paths;
}

double PathLength(const FlightPath& path) {
  double len = 0.0;
  for (int k = 0; k < 3; ++k) len += (path.vertex[k] - path.vertex[k + 1]).norm();
  return len;
}

Vec3 PointAt(const FlightPath& path, double s_m) {
  double s = std::max(0.0, s_m);
  for (int k = 0; k < 3; ++k) {
    const double len = (path.vertex[k] - path.vertex[k + 1]).norm();
    if (s <= len && len > 0.0) {
      return path.vertex[k] + (s / len) * (path.vertex[k + 1] - path.vertex[k]);
    }
    s -= len;
  }
  return path.vertex[3];
}

}  // namespace swarmsim::takeoff
