#include "swarmsim/assignment/assignment.h"

#include <stdexcept>
#include <string>

#include "methods.h"
#include "swarmsim/assignment/lap.h"
#include "swarmsim/geometry/close_pairs.h"
#include "swarmsim/geometry/planning_input.h"

namespace swarmsim::assignment {
namespace {

void Validate(std::span<const Vec3> ground, std::span<const Vec3> air,
              double collision_distance_m) {
  if (ground.size() != air.size()) {
    throw std::invalid_argument("assignment: " + std::to_string(ground.size()) +
                                " ground positions but " + std::to_string(air.size()) +
                                " air slots; the counts must be equal");
  }
  geometry::CheckPositions(ground, "ground");
  geometry::CheckPositions(air, "air");
  geometry::CheckLength(collision_distance_m, "collision_distance_m", "distance", false);
}

}  // namespace

AssignmentReport Evaluate(std::span<const Vec3> ground, std::span<const Vec3> air,
                          std::span<const int> slot_of_uav, double collision_distance_m,
                          bool count_collisions) {
  Validate(ground, air, collision_distance_m);
  const std::size_t n = ground.size();
  if (slot_of_uav.size() != n) {
    throw std::invalid_argument("assignment: slot_of_uav has " +
                                std::to_string(slot_of_uav.size()) + " entries, need " +
                                std::to_string(n));
  }
  std::vector<char> used(n, 0);
  for (int s : slot_of_uav) {
    if (s < 0 || static_cast<std::size_t>(s) >= n || used[s]) {
      throw std::invalid_argument("assignment: slot_of_uav is not a permutation of 0.." +
                                  std::to_string(n) + "-1 (slot " + std::to_string(s) + ")");
    }
    used[s] = 1;
  }
  AssignmentReport report;
  std::vector<Vec3> paths;
  paths.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    report.total_distance_m += (ground[i] - air[slot_of_uav[i]]).norm();
    paths.push_back(ground[i]);
    paths.push_back(air[slot_of_uav[i]]);
  }
  report.potential_collisions =
      count_collisions
          ? static_cast<int>(geometry::ClosePathPairs(paths, 2, collision_distance_m).size())
          : -1;
  return report;
}

AssignmentResult Assign(std::span<const Vec3> ground, std::span<const Vec3> air,
                        const AssignmentParams& params) {
  Validate(ground, air, params.collision_distance_m);
  const int n = static_cast<int>(ground.size());
  AssignmentResult result;
  switch (params.method) {
    case Method::kBruteForce:
      if (n > kBruteForceMaxUavs) {
        throw std::invalid_argument(
            "assignment: brute_force accepts at most " + std::to_string(kBruteForceMaxUavs) +
            " UAVs (it tries all n! permutations), got " + std::to_string(n) +
            "; use kuhn_munkres for an exact assignment of more UAVs");
      }
      result.slot_of_uav = detail::BruteForce(n, DistanceMatrix(ground, air));
      break;
    case Method::kHeuristic:
      result.slot_of_uav = detail::Heuristic(ground, air);
      break;
    case Method::kKuhnMunkres:
      SolveLap(n, DistanceMatrix(ground, air), result.slot_of_uav);
      break;
    case Method::kRandom:
      result.slot_of_uav = detail::RandomPermutation(n, params.seed);
      break;
  }
  result.report = Evaluate(ground, air, result.slot_of_uav, params.collision_distance_m,
                           params.count_collisions);
  return result;
}

const EnumTable<Method>& MethodNames() {
  static const EnumTable<Method> names{{Method::kBruteForce, "brute_force"},
                                       {Method::kHeuristic, "heuristic"},
                                       {Method::kKuhnMunkres, "kuhn_munkres"},
                                       {Method::kRandom, "random"}};
  return names;
}

}  // namespace swarmsim::assignment
