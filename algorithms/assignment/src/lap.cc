#include "swarmsim/assignment/lap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "swarmsim/geometry/planning_input.h"

namespace swarmsim::assignment {

std::vector<double> DistanceMatrix(std::span<const Vec3> ground, std::span<const Vec3> air) {
  const std::size_t n = ground.size();
  if (air.size() != n) {
    throw std::invalid_argument("DistanceMatrix: " + std::to_string(n) + " ground vs " +
                                std::to_string(air.size()) + " air positions, need as many");
  }
  geometry::CheckPositions(ground, "ground");
  geometry::CheckPositions(air, "air");
  // Slots as structure of arrays so that each row is one vectorisable loop.
  std::vector<double> ax(n), ay(n), az(n);
  for (std::size_t j = 0; j < n; ++j) {
    ax[j] = air[j].x();
    ay[j] = air[j].y();
    az[j] = air[j].z();
  }
  std::vector<double> cost(n * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double gx = ground[i].x(), gy = ground[i].y(), gz = ground[i].z();
    double* row = cost.data() + i * n;
    for (std::size_t j = 0; j < n; ++j) {
      const double dx = ax[j] - gx, dy = ay[j] - gy, dz = az[j] - gz;
      row[j] = std::sqrt(dx * dx + dy * dy + dz * dz);
    }
  }
  return cost;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Solver state: x = column of each row, y = row of each column (−1: none),
// v = column prices; the reduced cost of (i, j) is c[i][j] − v[j]. Every
// assigned row holds a column of minimum reduced cost in its row.
struct State {
  std::vector<int>& x;
  std::vector<int> y;
  std::vector<double> v;
  std::vector<int> free_rows;
};

// Jonker & Volgenant, "A shortest augmenting path algorithm for dense and
// sparse linear assignment problems", Computing 38 (1987): column
// reduction, reduction transfer, two rounds of augmenting row reduction.
// Written from the paper's description.
void InitJonkerVolgenant(int n, const double* c, State& st) {
  std::vector<int>& x = st.x;
  std::vector<int>& y = st.y;
  std::vector<double>& v = st.v;
  std::vector<int>& free_rows = st.free_rows;
  std::vector<int> matches(n, 0);  // columns whose minimum is in this row
  // 1. Column reduction, columns in reverse order: each column goes to the
  // row of its minimum if that row has none cheaper yet.
  for (int j = n - 1; j >= 0; --j) {
    double best = c[j];
    int imin = 0;
    for (int i = 1; i < n; ++i) {
      const double h = c[static_cast<std::size_t>(i) * n + j];
      if (h < best) {
        best = h;
        imin = i;
      }
    }
    v[j] = best;
    if (++matches[imin] == 1) {
      x[imin] = j;
      y[j] = imin;
    } else if (v[j] < v[x[imin]]) {
      const int j1 = x[imin];
      x[imin] = j;
      y[j] = imin;
      y[j1] = -1;
    } else {
      y[j] = -1;
    }
  }

  // 2. Reduction transfer from rows that won exactly one column.
  for (int i = 0; i < n; ++i) {
    if (matches[i] == 0) {
      free_rows.push_back(i);
    } else if (matches[i] == 1) {
      const int j1 = x[i];
      const double* row = c + static_cast<std::size_t>(i) * n;
      double best = kInf;
      for (int j = 0; j < n; ++j) {
        if (j != j1) best = std::min(best, row[j] - v[j]);
      }
      if (best < kInf) v[j1] -= best;
    }
  }

  // 3. Augmenting row reduction, two rounds. A budget of 2n re-queues keeps
  // it from cycling on near-ties (floating point) and from long chains of
  // displacements that the augmentation below does faster (measured: 8n + 1000
  // made the 100-UAV matrix instance 4x slower); rows left over go to the
  // exact augmentation.
  long long budget = 2LL * n;
  for (int round = 0; round < 2; ++round) {
    std::size_t k = 0;
    const std::size_t previous = free_rows.size();
    std::size_t kept = 0;
    while (k < previous) {
      const int i = free_rows[k++];
      const double* row = c + static_cast<std::size_t>(i) * n;
      double umin = row[0] - v[0];
      double usub = kInf;
      int j1 = 0;
      int j2 = -1;
      for (int j = 1; j < n; ++j) {
        const double h = row[j] - v[j];
        if (h < usub) {
          if (h >= umin) {
            usub = h;
            j2 = j;
          } else {
            usub = umin;
            umin = h;
            j2 = j1;
            j1 = j;
          }
        }
      }
      int i0 = y[j1];
      const bool strict = umin < usub;
      if (strict) {
        v[j1] -= usub - umin;
      } else if (i0 >= 0 && j2 >= 0) {
        j1 = j2;
        i0 = y[j2];
      }
      x[i] = j1;
      y[j1] = i;
      if (i0 >= 0) {
        x[i0] = -1;
        if (strict && --budget > 0) {
          free_rows[--k] = i0;  // try the displaced row again at once
        } else {
          free_rows[kept++] = i0;
        }
      }
    }
    free_rows.resize(kept);
  }
}

// The best and second-best value of −row[j] − price[j] over j < n, and the
// first j holding the best: one bid of the auction, its hot loop. W lanes
// each keep their own best two, merged at the end; the result is the same for
// every W (the first index of the maximum, the second-largest value).
struct Bid {
  double best;
  double second;
  int jbest;
};

// GCC vector types of W doubles and W 64-bit lane masks / indices.
template <int W>
struct Lanes;
template <>
struct Lanes<2> {
  typedef double Vd __attribute__((vector_size(16)));
  typedef long long Vi __attribute__((vector_size(16)));
};
template <>
struct Lanes<4> {
  typedef double Vd __attribute__((vector_size(32)));
  typedef long long Vi __attribute__((vector_size(32)));
};

template <int W>
[[gnu::always_inline]] inline Bid BestTwo(int n, const double* row, const double* price) {
  using Vd = typename Lanes<W>::Vd;
  using Vi = typename Lanes<W>::Vi;
  Bid out{-kInf, -kInf, 0};
  int j = 0;
  if (n >= 2 * W) {
    Vd best, second;
    Vi index, current, step;
    for (int l = 0; l < W; ++l) {
      best[l] = second[l] = -kInf;
      index[l] = 0;
      current[l] = l;
      step[l] = W;
    }
    for (; j + W <= n; j += W) {
      Vd r, p;
      std::memcpy(&r, row + j, sizeof r);
      std::memcpy(&p, price + j, sizeof p);
      const Vd value = -r - p;
      const Vi above_best = value > best;
      const Vi above_second = value > second;
      second = above_best ? best : (above_second ? value : second);
      best = above_best ? value : best;
      index = above_best ? current : index;
      current += step;
    }
    int lane = 0;
    for (int l = 1; l < W; ++l) {
      if (best[l] > best[lane] || (best[l] == best[lane] && index[l] < index[lane])) lane = l;
    }
    out = {best[lane], second[lane], static_cast<int>(index[lane])};
    for (int l = 0; l < W; ++l) {
      if (l != lane) out.second = std::max(out.second, best[l]);
    }
  }
  for (; j < n; ++j) {
    const double value = -row[j] - price[j];
    if (value > out.second) {
      if (value > out.best) {
        out.second = out.best;
        out.best = value;
        out.jbest = j;
      } else {
        out.second = value;
      }
    }
  }
  return out;
}

// BestTwo with four lanes where the processor has AVX2, else two (SSE2, every
// x86-64); both give the same bid.
[[gnu::target("avx2")]] Bid BestTwoAvx2(int n, const double* row, const double* price) {
  return BestTwo<4>(n, row, price);
}
Bid BestTwoSse2(int n, const double* row, const double* price) { return BestTwo<2>(n, row, price); }
Bid BestBid(int n, const double* row, const double* price) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2 ? BestTwoAvx2(n, row, price) : BestTwoSse2(n, row, price);
}

// ε-scaling forward auction (Bertsekas) for the prices only: rows bid for
// their best column (benefit −c), raising its price by (best − second best)
// + ε; ε starts at max |cost| / 4 and shrinks tenfold per phase down to
// 1e-7 · max |cost|. Its prices are then nearly optimal, so that the exact
// shortest augmenting paths that follow, started from an empty assignment
// with v = −price, stay short. A phase that needs more than 100·n bids ends
// early; exactness never depends on the auction.
void InitAuction(int n, const double* c, State& st) {
  double scale = 0.0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(n) * n; ++k) {
    scale = std::max(scale, std::fabs(c[k]));
  }
  const double eps_final = 1e-7 * scale;
  double eps = 0.25 * scale;
  std::vector<double> price(n, 0.0);
  std::vector<int> owner(n, -1);
  std::vector<int> queue;
  queue.reserve(n);
  while (scale > 0.0) {
    std::fill(owner.begin(), owner.end(), -1);
    queue.clear();
    for (int i = n - 1; i >= 0; --i) queue.push_back(i);
    long long bids = 0;
    while (!queue.empty() && bids < 100LL * n) {
      const int i = queue.back();
      queue.pop_back();
      Bid bid = BestBid(n, c + static_cast<std::size_t>(i) * n, price.data());
      if (n == 1) bid.second = bid.best;
      price[bid.jbest] += bid.best - bid.second + eps;
      const int previous = owner[bid.jbest];
      owner[bid.jbest] = i;
      if (previous >= 0) queue.push_back(previous);
      ++bids;
    }
    if (eps <= eps_final) break;
    eps = std::max(0.1 * eps, eps_final);
  }
  for (int j = 0; j < n; ++j) st.v[j] = -price[j];
  st.free_rows.resize(n);
  for (int i = 0; i < n; ++i) st.free_rows[i] = i;
}

// Zero prices, every row free, rows with the cheapest entries first (those
// nearest to some slot claim it before the others).
void InitZero(int n, const double* c, State& st) {
  std::vector<double> key(n);
  for (int i = 0; i < n; ++i) {
    const double* row = c + static_cast<std::size_t>(i) * n;
    key[i] = *std::min_element(row, row + n);
  }
  st.free_rows.resize(n);
  for (int i = 0; i < n; ++i) st.free_rows[i] = i;
  std::stable_sort(st.free_rows.begin(), st.free_rows.end(),
                   [&](int a, int b) { return key[a] < key[b]; });
}

// True if in every sampled row the middle 90 % of the costs lie within the
// row's median of each other: the costs barely depend on the
// column (a few outliers such as a slot at the centre aside), so zero prices
// are already close to optimal.
bool FlatRows(int n, const double* c) {
  if (n < 20) return false;
  const int step = std::max(1, n / 16);
  std::vector<double> row_copy(n);
  const int k5 = n / 20, k50 = n / 2, k95 = n - 1 - n / 20;
  for (int i = 0; i < n; i += step) {
    const double* row = c + static_cast<std::size_t>(i) * n;
    row_copy.assign(row, row + n);
    std::nth_element(row_copy.begin(), row_copy.begin() + k50, row_copy.end());
    const double median = row_copy[k50];
    std::nth_element(row_copy.begin(), row_copy.begin() + k5, row_copy.end());
    const double q5 = row_copy[k5];
    std::nth_element(row_copy.begin(), row_copy.begin() + k95, row_copy.end());
    const double q95 = row_copy[k95];
    if (!(q95 - q5 < median)) return false;
  }
  return true;
}

// Shortest augmenting path (Dijkstra on reduced costs) for each free row.
void Augment(int n, const double* c, State& st) {
  std::vector<int>& x = st.x;
  std::vector<int>& y = st.y;
  std::vector<double>& v = st.v;
  const std::vector<int>& free_rows = st.free_rows;
  // 4. Shortest augmenting path (Dijkstra on reduced costs) for each row
  // still free. One pass per scanned row both relaxes the distances of the
  // columns not yet reached and finds the next closest one (as in Crouse,
  // IEEE TAES 2016), over a compact list of those columns.
  std::vector<double> d(n);
  std::vector<int> pred(n);
  std::vector<int> unscanned(n);  // columns not yet scanned: unscanned[0, remaining)
  std::vector<int> scanned(n);    // columns scanned, in order
  for (const int start : free_rows) {
    const double* srow = c + static_cast<std::size_t>(start) * n;
    for (int j = 0; j < n; ++j) {
      d[j] = srow[j] - v[j];
      pred[j] = start;
      unscanned[j] = j;
    }
    int remaining = n;
    int nscanned = 0;
    int end = -1;
    double dmin = 0.0;
    // Closest column among the initial distances.
    int kbest = 0;
    {
      double best = kInf;
      for (int k = 0; k < remaining; ++k) {
        const int j = unscanned[k];
        if (d[j] < best || (d[j] == best && y[j] < 0)) {
          best = d[j];
          kbest = k;
        }
      }
    }
    while (true) {
      const int j1 = unscanned[kbest];
      dmin = d[j1];
      unscanned[kbest] = unscanned[--remaining];
      if (y[j1] < 0) {
        end = j1;
        break;
      }
      scanned[nscanned++] = j1;
      const int i = y[j1];
      const double* row = c + static_cast<std::size_t>(i) * n;
      const double h = row[j1] - v[j1] - dmin;
      double best = kInf;
      kbest = -1;
      // Branch-free (conditional moves): which column wins is data-dependent
      // and mispredicted branches cost more than the loop's arithmetic.
      for (int k = 0; k < remaining; ++k) {
        const int j = unscanned[k];
        const double r = row[j] - v[j] - h;
        const bool shorter = r < d[j];
        const double dj = shorter ? r : d[j];
        d[j] = dj;
        pred[j] = shorter ? i : pred[j];
        const bool closest = dj < best;
        best = closest ? dj : best;
        kbest = closest ? k : kbest;
      }
      if (kbest < 0) {
        // Unreachable with the costs CheckCosts accepts (every distance stays finite).
        throw std::logic_error("SolveLap: no augmenting path");
      }
    }
    // Update the prices of the scanned columns.
    for (int k = 0; k < nscanned; ++k) {
      const int j = scanned[k];
      v[j] += d[j] - dmin;
    }
    // Augment along the predecessor chain.
    int j = end;
    while (true) {
      const int i = pred[j];
      y[j] = i;
      const int next = x[i];
      x[i] = j;
      if (i == start) break;
      j = next;
    }
  }
}

// Throws std::invalid_argument unless cost holds n² finite entries within ±kLapMaxCost.
void CheckCosts(int n, std::span<const double> cost) {
  if (n < 0 || cost.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(n)) {
    throw std::invalid_argument("cost: " + std::to_string(cost.size()) +
                                " entries for n = " + std::to_string(n) + ", need n²");
  }
  for (std::size_t k = 0; k < cost.size(); ++k) {
    if (!std::isfinite(cost[k])) throw std::invalid_argument("cost: every entry must be finite");
    if (std::fabs(cost[k]) > kLapMaxCost) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "cost: entry [%zu, %zu] = %g is beyond ±%g", k / n, k % n,
                    cost[k], kLapMaxCost);
      throw std::invalid_argument(buf);
    }
  }
}

}  // namespace

double SolveLap(int n, std::span<const double> cost, std::vector<int>& col_of_row, LapInit init) {
  CheckCosts(n, cost);
  col_of_row.assign(n, -1);
  if (n == 0) return 0.0;
  const double* c = cost.data();
  State st{col_of_row, std::vector<int>(n, -1), std::vector<double>(n, 0.0), {}};
  st.free_rows.reserve(n);
  if (init == LapInit::kAutomatic) {
    init = n > kLapAuctionMinSize ? LapInit::kAuction
           : FlatRows(n, c)       ? LapInit::kZero
                                  : LapInit::kJonkerVolgenant;
  }
  if (init == LapInit::kJonkerVolgenant) {
    InitJonkerVolgenant(n, c, st);
  } else if (init == LapInit::kZero) {
    InitZero(n, c, st);
  } else {
    InitAuction(n, c, st);
  }
  Augment(n, c, st);
  const std::vector<int>& x = st.x;
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    if (x[i] < 0) throw std::logic_error("SolveLap: row " + std::to_string(i) + " left unassigned");
    total += c[static_cast<std::size_t>(i) * n + x[i]];
  }
  return total;
}

const EnumTable<LapInit>& LapInitNames() {
  static const EnumTable<LapInit> names{{LapInit::kAutomatic, "automatic"},
                                        {LapInit::kAuction, "auction"},
                                        {LapInit::kJonkerVolgenant, "jonker_volgenant"},
                                        {LapInit::kZero, "zero"}};
  return names;
}

}  // namespace swarmsim::assignment
