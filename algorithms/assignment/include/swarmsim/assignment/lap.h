// Dense linear assignment: the exact solver behind Method::kKuhnMunkres,
// exposed for benchmarks and other cost matrices.
#pragma once

#include <span>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::assignment {

// Row-major n × n matrix of 3-D distances: cost[i·n + j] = |ground[i] − air[j]|, m.
// Requires ground.size() == air.size().
std::vector<double> DistanceMatrix(std::span<const Vec3> ground, std::span<const Vec3> air);

// How the solver finds its starting prices before the shortest augmenting
// paths; both give the same, exact optimum.
enum class LapInit {
  kAutomatic,        // kZero for flat rows (the middle 90 % of every sampled row within
                     // its median: e.g. a circle far around the ground), else
                     // kJonkerVolgenant for n ≤ kLapAuctionMinSize, else kAuction
  kAuction,          // ε-scaling auction prices (fastest on large formation instances)
  kJonkerVolgenant,  // column reduction, reduction transfer, augmenting row reduction
  kZero,             // zero prices, rows in ascending order of their cheapest cost
};

// Smallest n for which kAutomatic uses the auction (below it the auction's
// fixed phases cost more than they save; measured in docs/performance.md).
inline constexpr int kLapAuctionMinSize = 600;

// Minimum-cost perfect matching of a dense row-major n × n cost matrix with
// finite costs: starting prices from `init`, then Jonker–Volgenant shortest
// augmenting paths for every row left free. Exact. Fills col_of_row (size n)
// and returns the total cost summed in row order. n = 0 returns 0.
double SolveLap(int n, std::span<const double> cost, std::vector<int>& col_of_row,
                LapInit init = LapInit::kAutomatic);

}  // namespace swarmsim::assignment
