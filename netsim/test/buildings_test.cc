#include "swarmsim/netsim/buildings.h"

#include <gtest/gtest.h>

#include <cmath>

#include "swarmsim/core/random.h"
#include "swarmsim/netsim/network.h"
#include "test_util.h"

namespace swarmsim::netsim {
namespace {

Building Box(double x0, double y0, double x1, double y1, double h) {
  return Building{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, 0.0, h};
}

TEST(Buildings, BelowTheRoofCostsNineDbPerWallAndPointFourPerMetre) {
  const Buildings b({Box(-10, -10, 10, 10, 20)});
  const BuildingParams p;
  const Obstruction o = b.Trace({-50, 0, 10}, {50, 0, 10});
  EXPECT_EQ(o.walls, 2);
  EXPECT_NEAR(o.inside_m, 20.0, 1e-9);
  EXPECT_NEAR(b.LossDb({-50, 0, 10}, {50, 0, 10}, p), 2 * 9.0 + 20 * 0.4, 1e-9);
  // Diagonal through the box: 20 * sqrt(2) m inside.
  EXPECT_NEAR(b.LossDb({-50, -50, 5}, {50, 50, 5}, p), 18.0 + 0.4 * 20 * std::sqrt(2.0), 1e-9);
}

TEST(Buildings, AboveTheRoofLosesNothing) {
  const Buildings b({Box(-10, -10, 10, 10, 20)});
  EXPECT_EQ(b.LossDb({-50, 0, 30}, {50, 0, 30}, BuildingParams{}), 0.0);
  EXPECT_EQ(b.LossDb({-50, 0, 20}, {50, 0, 20}, BuildingParams{}), 0.0);  // at roof height
}

TEST(Buildings, OnlyThePartOfARisingRayBelowTheRoofCounts) {
  const Buildings b({Box(-10, -10, 10, 10, 20)});
  // z rises 0 -> 40 over x -50 -> 50: enters at x = -10 (z = 16, a wall),
  // reaches the roof at x = 0 (z = 20) and leaves through it (not a wall).
  const Obstruction o = b.Trace({-50, 0, 0}, {50, 0, 40});
  EXPECT_EQ(o.walls, 1);
  EXPECT_NEAR(o.inside_m, 0.1 * std::hypot(100.0, 40.0), 1e-9);
}

TEST(Buildings, IndexFindsEveryBuildingOnALongRay) {
  std::vector<Building> city;
  for (int i = 0; i < 20; ++i) city.push_back(Box(100.0 * i, -5, 100.0 * i + 10, 5, 30));
  for (double cell : {7.0, 50.0, 1000.0}) {
    const Buildings b(city, cell);
    const Obstruction o = b.Trace({-50, 0.5, 10}, {2050, -0.5, 10});
    EXPECT_EQ(o.walls, 40) << "cell " << cell;
    EXPECT_NEAR(o.inside_m, 200.0, 0.01) << "cell " << cell;
  }
}

TEST(Buildings, GridTraversalFindsWhatABruteForceSearchFinds) {
  RandomStream rng(3);
  std::vector<Building> city;
  for (int i = 0; i < 300; ++i) {
    const double x = 1000 * rng.Uniform(), y = 1000 * rng.Uniform();
    const double w = 5 + 30 * rng.Uniform(), h = 5 + 30 * rng.Uniform();
    // Irregular pentagons, some concave.
    city.push_back(Building{
        {{x, y}, {x + w, y + 3}, {x + w * 0.6, y + h * 0.4}, {x + w, y + h}, {x - 2, y + h}},
        0.0,
        5 + 40 * rng.Uniform()});
  }
  const Buildings indexed(city, 25.0);
  const Buildings brute(city, 1e7);  // one cell: every building is a candidate
  int obstructed = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec3 a{1100 * rng.Uniform() - 50, 1100 * rng.Uniform() - 50, 50 * rng.Uniform()};
    const Vec3 b{1100 * rng.Uniform() - 50, 1100 * rng.Uniform() - 50, 50 * rng.Uniform()};
    const Obstruction x = indexed.Trace(a, b), y = brute.Trace(a, b);
    ASSERT_EQ(x.walls, y.walls) << k;
    ASSERT_NEAR(x.inside_m, y.inside_m, 1e-9) << k;
    obstructed += x.walls > 0;
  }
  EXPECT_GT(obstructed, 1000);
}

TEST(Buildings, GrazingContactsCostNothingWhateverTheCellSize) {
  // UAVs on a 20 m lattice whose lines run along building walls and through
  // their corners (the benchmark city): a ray touching a corner or running
  // along a wall is not attenuated, so no grid cell size changes a result.
  std::vector<Building> city;
  int k = 0;
  for (double x = -100; x < 740; x += 60) {
    for (double y = -100; y < 740; y += 60) {
      city.push_back(Building{{{x, y}, {x + 20, y}, {x + 20, y + 20}, {x, y + 20}},
                              0.0,
                              25.0 + 20.0 * ((k++ * 7) % 10) / 10.0});
    }
  }
  const Buildings ref(city, 1e7);
  // Along the wall y = 20 of the block [20, 40] x [20, 40], and corner to corner.
  EXPECT_EQ(ref.LossDb({0, 20, 10}, {60, 20, 10}, BuildingParams{}), 0.0);
  EXPECT_EQ(ref.Trace({0, 40, 10}, {40, 0, 10}).walls, 0);  // touches the corner (20, 20)
  EXPECT_EQ(ref.Trace({0, 60, 10}, {60, 0, 10}).walls, 2);  // corner to corner, through it
  for (double cell : {20.0, 30.0, 50.0, 100.0}) {
    const Buildings b(city, cell);
    int compared = 0;
    for (int i = 0; i < 32; ++i) {
      for (int j = 0; j < 32; ++j) {
        const Vec3 a{20.0 * i, 20.0 * j, 30}, c{20.0 * j, 20.0 * ((i * 7 + j) % 32), 30};
        const Obstruction x = b.Trace(a, c), y = ref.Trace(a, c);
        ASSERT_EQ(x.walls, y.walls) << "cell " << cell << " from " << a.x() << "," << a.y();
        ASSERT_NEAR(x.inside_m, y.inside_m, 1e-9);
        compared += y.walls > 0;
      }
    }
    EXPECT_GT(compared, 300);
  }
}

TEST(Buildings, NetworkLinkBudgetIncludesTheBuilding) {
  ChannelConfig c = testing::DcfConfig();
  const std::vector<Vec3> low = {{-50, 0, 10}, {50, 0, 10}};
  const std::vector<Vec3> high = {{-50, 0, 30}, {50, 0, 30}};
  Network open(c, 2, 1);
  Network city(c, 2, 1, Buildings({Box(-10, -10, 10, 10, 20)}));
  for (const auto& pos : {low, high}) {
    open.SetPositions(open.Now(), pos);
    city.SetPositions(city.Now(), pos);
    open.AdvanceTo(open.Now() + 1);
    city.AdvanceTo(city.Now() + 1);
    const double expected = pos[0].z() < 20 ? 26.0 : 0.0;
    EXPECT_NEAR(open.MeanRxPowerDbm(0, 1) - city.MeanRxPowerDbm(0, 1), expected, 1e-9);
  }
  // 60 m apart, below the roof the 26 dB push the link (-74.0 dBm in the
  // open) to -100 dBm, under the -82 dBm preamble detection but above the
  // -101 dBm floor: nothing is delivered, each frame counts as below
  // sensitivity. Above the roof everything arrives.
  Network below(c, 2, 1, Buildings({Box(-10, -10, 10, 10, 20)}));
  below.SetPositions(0, std::vector<Vec3>{{-30, 0, 10}, {30, 0, 10}});
  Network above(c, 2, 1, Buildings({Box(-10, -10, 10, 10, 20)}));
  above.SetPositions(0, std::vector<Vec3>{{-30, 0, 30}, {30, 0, 30}});
  std::vector<testing::Tx> txs;
  testing::Periodic(txs, 0, kNsPerMs, 10 * kNsPerMs, 100);
  EXPECT_EQ(testing::Drive(below, txs, kNsPerS + kNsPerMs).size(), 0u);
  EXPECT_EQ(below.GetStatistics().nodes[1].rx.lost_range, 100u);
  EXPECT_EQ(testing::Drive(above, txs, kNsPerS + kNsPerMs).size(), 100u);
}

}  // namespace
}  // namespace swarmsim::netsim
