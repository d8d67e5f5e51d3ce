// Airborne-position assignment (thesis ch. 4): which UAV on the ground flies
// to which slot of the air formation. One pure request → response function,
// so that a bus service or an agent can wrap it without state.
//
// Bus: none here (library only); the take-off module's service publishes the
// result.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::assignment {

// Assignment methods.
enum class Method {
  kBruteForce,   // every permutation (Algorithm 4.1), exact, n ≤ 10 only
  kHeuristic,    // Algorithm 4.2: slots far from the ground centre pick first, O(n²)
  kKuhnMunkres,  // exact minimum total distance, O(n³) (Jonker–Volgenant solver)
  kRandom,       // seeded random permutation (baseline)
};

// Largest swarm the brute force accepts (10! ≈ 3.6 million permutations).
inline constexpr int kBruteForceMaxUavs = 10;

// Parameters of one assignment request.
struct AssignmentParams {
  Method method = Method::kKuhnMunkres;  // how to assign
  std::uint64_t seed = 0;                // kRandom: the permutation's stream is (seed, kPlanning,
                                         // PlanningPurpose::kAssignment)
  double collision_distance_m = 5.0;     // straight paths closer than this are a
                                         // potential collision (thesis: 5 m, GPS error);
                                         // finite, > 0 and at most geometry::kMaxCoordinateM
  bool count_collisions = true;          // false skips the collision count (it is
                                         // O(n²) worst case; reported as −1)
};

// Quality of an assignment.
struct AssignmentReport {
  double total_distance_m = 0.0;  // Σ 3-D distance ground → slot, summed in UAV order, m
  int potential_collisions = 0;   // pairs of straight ground → slot segments closer than
                                  // collision_distance_m; −1 if not counted
};

// The response: slot of every UAV and its quality.
struct AssignmentResult {
  std::vector<int> slot_of_uav;  // slot_of_uav[uav] = index into the air slots; a permutation
  AssignmentReport report;       // total distance and potential collisions
};

// Assigns ground[i] (UAV i) to air[slot_of_uav[i]] with the chosen method.
// Cost is the 3-D Euclidean distance. Throws std::invalid_argument if the
// counts differ, a coordinate is not finite or beyond ±geometry::kMaxCoordinateM
// ("ground: position 3 has a coordinate that is not finite"), collision_distance_m
// is out of range, or brute force gets more than kBruteForceMaxUavs UAVs. Empty
// input gives an empty result. kKuhnMunkres: where several assignments are
// optimal, the one SolveLap returns (deterministic for a given input).
AssignmentResult Assign(std::span<const Vec3> ground, std::span<const Vec3> air,
                        const AssignmentParams& params);

// Total distance and potential collisions of a given assignment
// (slot_of_uav must be a permutation of 0..n−1; positions and
// collision_distance_m are checked as in Assign; throws std::invalid_argument
// otherwise).
AssignmentReport Evaluate(std::span<const Vec3> ground, std::span<const Vec3> air,
                          std::span<const int> slot_of_uav, double collision_distance_m,
                          bool count_collisions = true);

// The names used in scenario files: "brute_force", "heuristic", "kuhn_munkres", "random".
const EnumTable<Method>& MethodNames();

}  // namespace swarmsim::assignment
