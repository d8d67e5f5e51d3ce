#include "swarmsim/assignment/lap.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "swarmsim/core/random.h"
#include "swarmsim/geometry/planning_streams.h"

namespace swarmsim::assignment {
namespace {

// Independent reference: the textbook O(n³) Hungarian algorithm with
// potentials (one row added at a time, Dijkstra over columns).
double ReferenceHungarian(int n, const std::vector<double>& c) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = c[(i0 - 1) * n + (j - 1)] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  double total = 0;
  for (int j = 1; j <= n; ++j) total += c[(p[j] - 1) * n + (j - 1)];
  return total;
}

void ExpectPermutation(const std::vector<int>& x) {
  std::vector<int> s = x;
  std::sort(s.begin(), s.end());
  for (std::size_t i = 0; i < s.size(); ++i) ASSERT_EQ(s[i], static_cast<int>(i));
}

TEST(Lap, SmallKnownMatrix) {
  // Optimum 5 = c[0][1] + c[1][0] + c[2][2] = 1 + 2 + 2.
  const std::vector<double> c{4, 1, 3, 2, 0, 5, 3, 2, 2};
  for (LapInit init :
       {LapInit::kAutomatic, LapInit::kAuction, LapInit::kJonkerVolgenant, LapInit::kZero}) {
    std::vector<int> x;
    EXPECT_DOUBLE_EQ(SolveLap(3, c, x, init), 5.0);
    EXPECT_EQ(x, (std::vector<int>{1, 0, 2}));
  }
}

TEST(Lap, TrivialSizes) {
  std::vector<int> x;
  EXPECT_EQ(SolveLap(0, {}, x), 0.0);
  EXPECT_TRUE(x.empty());
  EXPECT_EQ(SolveLap(1, std::vector<double>{7.5}, x), 7.5);
  EXPECT_EQ(x, std::vector<int>{0});
  EXPECT_EQ(SolveLap(2, std::vector<double>{0, 0, 0, 0}, x), 0.0);  // all-zero costs
  EXPECT_EQ(SolveLap(1, std::vector<double>{7.5}, x, LapInit::kJonkerVolgenant), 7.5);
}

// Every initialisation of SolveLap finds a permutation of the reference's optimal cost
// on the n x n matrix `c`.
void ExpectEveryInitMatchesReference(int n, const std::vector<double>& c) {
  const double ref = ReferenceHungarian(n, c);
  for (LapInit init :
       {LapInit::kAutomatic, LapInit::kAuction, LapInit::kJonkerVolgenant, LapInit::kZero}) {
    std::vector<int> x;
    const double ours = SolveLap(n, c, x, init);
    ExpectPermutation(x);
    EXPECT_NEAR(ours, ref, 1e-9 * std::max(1.0, ours))
        << "n=" << n << " init=" << static_cast<int>(init);
  }
}

TEST(Lap, MatchesReferenceOnRandomAndTiedMatrices) {
  RandomStream rng(11, StreamComponent::kPlanning, geometry::PlanningPurpose::kInstances);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + static_cast<int>(rng.UniformInt(150));
    const bool ties = trial % 2 == 0;  // small integer costs: many ties
    std::vector<double> c(static_cast<std::size_t>(n) * n);
    for (double& e : c) e = ties ? static_cast<double>(rng.UniformInt(5)) : rng.Uniform(0, 1000);
    ExpectEveryInitMatchesReference(n, c);
  }
}

TEST(Lap, MatchesReferenceOnGeometricInstances) {
  RandomStream rng(12, StreamComponent::kPlanning, geometry::PlanningPurpose::kInstances);
  for (int trial = 0; trial < 6; ++trial) {
    const int n = 300;
    std::vector<Vec3> g(n), a(n);
    for (auto& p : g) p = {rng.Uniform(0, 200), rng.Uniform(0, 200), 0};
    for (int i = 0; i < n; ++i) {
      const int row = i / 17, column = i % 17;
      a[i] = {20.0 * column, 20.0 * row, 30};
    }
    const std::vector<double> c = DistanceMatrix(g, a);
    ExpectEveryInitMatchesReference(n, c);
  }
}

// Costs that are not finite, or so large that prices and path lengths would
// overflow, are an exception naming the entry, for every start (they used to
// abort the process: "SolveLap: no augmenting path").
TEST(Lap, RejectsCostsThatAreNotFiniteOrWouldOverflow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (LapInit init :
       {LapInit::kAutomatic, LapInit::kAuction, LapInit::kJonkerVolgenant, LapInit::kZero}) {
    std::vector<int> x;
    for (double bad : {nan, inf, -inf}) {
      EXPECT_THAT([&] { SolveLap(2, std::vector<double>{0, bad, 1, 0}, x, init); },
                  testing::ThrowsMessage<std::invalid_argument>(
                      testing::StrEq("cost: every entry must be finite")));
    }
    EXPECT_THAT([&] { SolveLap(2, std::vector<double>{0, 1, -1e300, 0}, x, init); },
                testing::ThrowsMessage<std::invalid_argument>(
                    testing::StrEq("cost: entry [1, 0] = -1e+300 is beyond ±1e+250")));
    EXPECT_THAT([&] { SolveLap(2, std::vector<double>{0, 1, 2}, x, init); },
                testing::ThrowsMessage<std::invalid_argument>(
                    testing::StrEq("cost: 3 entries for n = 2, need n²")));
    // The largest costs accepted still solve exactly.
    EXPECT_EQ(SolveLap(2, std::vector<double>{kLapMaxCost, -kLapMaxCost, -kLapMaxCost, 0}, x, init),
              -2 * kLapMaxCost);
  }
  // 1e155 m apart: the squared distance overflows; the positions are rejected first.
  const std::vector<Vec3> g{{0, 0, 0}, {1e155, 0, 0}};
  EXPECT_THAT([&] { DistanceMatrix(g, g); },
              testing::ThrowsMessage<std::invalid_argument>(testing::StrEq(
                  "ground: position 1 has a coordinate beyond ±1e+09 m (1e+155)")));
}

}  // namespace
}  // namespace swarmsim::assignment
