// Private: one function per assignment method, on a precomputed cost matrix
// or on the positions.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::assignment::detail {

// Algorithm 4.1 over a row-major n × n cost matrix; first minimum in
// lexicographic permutation order wins.
std::vector<int> BruteForce(int n, std::span<const double> cost);

// Algorithm 4.2 on the positions.
std::vector<int> Heuristic(std::span<const Vec3> ground, std::span<const Vec3> air);

// Seeded Fisher–Yates permutation of the slots, drawn from the stream
// (seed, kPlanning, PlanningPurpose::kAssignment).
std::vector<int> RandomPermutation(int n, std::uint64_t seed);

}  // namespace swarmsim::assignment::detail
