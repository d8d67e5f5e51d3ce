#include "swarmsim/formation/groups.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace swarmsim::formation {

namespace {

// Throws if any two positions are closer than `min_distance_m`.
void CheckSpacing(const std::vector<Vec3>& positions, double min_distance_m) {
  for (std::size_t i = 0; i < positions.size(); ++i) {
    for (std::size_t j = i + 1; j < positions.size(); ++j) {
      if ((positions[i] - positions[j]).norm() < min_distance_m - 1e-9) {
        throw std::invalid_argument(
            "formation: groups: air_group_distance_m is too small: positions " + std::to_string(i) +
            " and " + std::to_string(j) + " come closer than " + std::to_string(min_distance_m) +
            " m");
      }
    }
  }
}

}  // namespace

std::vector<Vec3> MakeGroupedFormation(const FormationParams& params, int groups,
                                       double group_distance_m) {
  if (groups < 1) {
    throw std::invalid_argument("formation: groups: " + std::to_string(groups) +
                                " is not allowed, need >= 1");
  }
  if (groups == 1 && group_distance_m == 0.0) return MakeFormation(params);
  if (groups > params.count - 1) {
    throw std::invalid_argument("formation: groups: " + std::to_string(groups) +
                                " groups need at least " + std::to_string(groups + 1) +
                                " UAVs, have " + std::to_string(params.count));
  }
  std::vector<Vec3> out{Vec3(params.centre.x(), params.centre.y(), params.altitude_m)};
  const int members = params.count - 1;
  for (int g = 0; g < groups; ++g) {
    const double angle = params.heading_rad + 2.0 * std::numbers::pi * g / groups;
    FormationParams group = params;
    group.count = members / groups + (g < members % groups ? 1 : 0);
    group.centre = Vec3(params.centre.x() + group_distance_m * std::cos(angle),
                        params.centre.y() + group_distance_m * std::sin(angle), 0.0);
    group.heading_rad = angle;
    const std::vector<Vec3> placed = MakeFormation(group);
    out.insert(out.end(), placed.begin(), placed.end());
  }
  CheckSpacing(out, params.min_distance_m);
  return out;
}

}  // namespace swarmsim::formation
