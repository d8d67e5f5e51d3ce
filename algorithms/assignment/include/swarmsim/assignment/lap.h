// Dense linear assignment: the exact solver behind Method::kKuhnMunkres,
// exposed for benchmarks and other cost matrices.
#pragma once

#include <span>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::assignment {

// Row-major n × n matrix of 3-D distances: cost[i·n + j] = |ground[i] − air[j]|, m.
// Throws std::invalid_argument unless ground.size() == air.size() and every
// position passes geometry::CheckPositions (keys "ground", "air").
std::vector<double> DistanceMatrix(std::span<const Vec3> ground, std::span<const Vec3> air);

// How the solver finds its starting prices before the shortest augmenting
// paths; all give the same, exact optimum cost (docs/performance.md compares
// their speed over the instance families of bench/assignment_vs_scipy.py).
enum class LapInit {
  kAutomatic,        // the default: kAuction above kLapAuctionMinSize (the fastest or near
                     // it on every family measured); up to it kZero for flat rows (the
                     // middle 90 % of every sampled row within its median: e.g. a circle
                     // far around the ground), else kJonkerVolgenant
  kAuction,          // ε-scaling auction prices
  kJonkerVolgenant,  // column reduction, reduction transfer, augmenting row reduction
  kZero,             // zero prices, rows in ascending order of their cheapest cost
                     // (scipy's start)
};

// Largest n for which kAutomatic keeps the zero / Jonker–Volgenant start: every
// instance family solves in well under 1 ms there (docs/performance.md), and the
// assignment chosen among equal optima stays the one the scenarios' recorded
// outputs (up to 100 UAVs) hold.
inline constexpr int kLapAuctionMinSize = 100;

// The names of LapInit: "automatic", "auction", "jonker_volgenant", "zero".
const EnumTable<LapInit>& LapInitNames();

// Largest |cost| SolveLap accepts: every price and path length it forms
// (at most about 4·n·max |cost|) stays finite.
inline constexpr double kLapMaxCost = 1e250;

// Minimum-cost perfect matching of a dense row-major n × n cost matrix:
// starting prices from `init`, then Jonker–Volgenant shortest augmenting
// paths for every row left free. Exact. Fills col_of_row (size n) and returns
// the total cost summed in row order. n = 0 returns 0. Throws
// std::invalid_argument ("cost: ...") unless cost has n² entries, each finite
// and within ±kLapMaxCost. Where several matchings are optimal, which one is
// returned depends on the costs and `init` only (deterministic); it need not
// be the one scipy's linear_sum_assignment returns.
double SolveLap(int n, std::span<const double> cost, std::vector<int>& col_of_row,
                LapInit init = LapInit::kAutomatic);

}  // namespace swarmsim::assignment
