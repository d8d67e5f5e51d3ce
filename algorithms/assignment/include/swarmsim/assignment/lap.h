// Dense linear assignment: the exact solver behind Method::kKuhnMunkres,
// exposed for benchmarks and other cost matrices.
#pragma once

#include <span>
#include <vector>

#include "swarmsim/geometry/vec3.h"

namespace swarmsim::assignment {

// Row-major n × n matrix of 3-D distances: cost[i·n + j] = |ground[i] − air[j]|, m.
// Requires ground.size() == air.size().
std::vector<double> DistanceMatrix(std::span<const geometry::Vec3> ground,
                                   std::span<const geometry::Vec3> air);

// Minimum-cost perfect matching of a dense row-major n × n cost matrix
// (Jonker–Volgenant: column reduction, reduction transfer, two rounds of
// augmenting row reduction, then shortest augmenting paths). Exact for
// finite costs. Fills col_of_row (size n) and returns the total cost summed
// in row order. n = 0 returns 0.
double SolveLap(int n, std::span<const double> cost, std::vector<int>& col_of_row);

}  // namespace swarmsim::assignment
