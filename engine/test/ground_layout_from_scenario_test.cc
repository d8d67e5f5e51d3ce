// uavs.layout in scenarios: the formation shapes and the thesis's two clusters
// on the ground, as the engine places the UAVs.
#include "ground_layout_from_scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace swarmsim::engine {
namespace {

using Points = std::vector<std::array<double, 3>>;

Points Of(const std::string& uavs, const std::string& extra = "") {
  return GroundPositionsFromScenario(
      scenario::LoadFromString("uavs: " + uavs + "\n" + extra, "layout.yaml"));
}

double MinSpacing(const Points& p) {
  double best = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      best = std::min(best, std::hypot(p[i][0] - p[j][0], p[i][1] - p[j][1]));
    }
  }
  return best;
}

TEST(GroundLayout, GridAndLineAreUnchanged) {
  const Points p = Of("{count: 4, spacing_m: 10, center_m: [100, 0, 0]}");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[0][0], 95.0);
  EXPECT_DOUBLE_EQ(p[3][1], 5.0);
  const Points l = Of("{count: 3, layout: line, spacing_m: 10}");
  EXPECT_DOUBLE_EQ(l[0][0], -10.0);
  EXPECT_DOUBLE_EQ(l[2][0], 10.0);
}

TEST(GroundLayout, LinearFollowsArduSimsOrderAlongTheHeading) {
  // Offsets 0, −d, +d, −2d, +2d along the axis; heading 90° = north.
  const Points p =
      Of("{count: 5, layout: linear, spacing_m: 10, center_m: [5, 7, 0], heading_deg: 90}");
  const double y[] = {7, -3, 17, -13, 27};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(p[i][0], 5.0, 1e-9) << i;
    EXPECT_NEAR(p[i][1], y[i], 1e-9) << i;
  }
}

TEST(GroundLayout, CircleHasTheCentreUavAndTheRingRadius) {
  // 9 UAVs: 8 on the ring, radius d / (2 sin(π/8)) so neighbours stay d apart.
  const Points p = Of("{count: 9, layout: circle, spacing_m: 10}");
  EXPECT_NEAR(std::hypot(p[0][0], p[0][1]), 0.0, 1e-12);
  const double r = 10.0 / (2.0 * std::sin(std::numbers::pi / 8.0));
  for (int i = 1; i < 9; ++i) EXPECT_NEAR(std::hypot(p[i][0], p[i][1]), r, 1e-9) << i;
  EXPECT_NEAR(MinSpacing(p), 10.0, 1e-9);
}

TEST(GroundLayout, EveryShapeKeepsTheSpacingAndTheCount) {
  for (const char* shape : {"linear", "circle", "matrix", "mesh", "random"}) {
    const Points p = Of(std::string("{count: 50, spacing_m: 10, layout: ") + shape + "}");
    ASSERT_EQ(p.size(), 50u) << shape;
    EXPECT_GE(MinSpacing(p), 10.0 - 1e-9) << shape;
  }
}

TEST(GroundLayout, RandomGroundDependsOnTheScenarioSeedOnly) {
  const Points a = Of("{count: 30, layout: random}", "seed: 3\n");
  const Points b = Of("{count: 30, layout: random}", "seed: 3\n");
  const Points c = Of("{count: 30, layout: random}", "seed: 4\n");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(GroundLayout, TwoClustersOfTheThesis) {
  // Fig. 4.11: 20 + 5 UAVs, 50 m apart inside each cluster, cluster centres 500 m apart.
  const Points p =
      Of("{count: 25, layout: two_clusters, spacing_m: 50, center_m: [0, 0, 0],"
         " clusters: {small_count: 5, separation_m: 500}}");
  ASSERT_EQ(p.size(), 25u);
  for (int i = 0; i < 20; ++i) EXPECT_LT(p[i][0], -100.0) << i;  // large cluster, west
  for (int i = 20; i < 25; ++i) EXPECT_GT(p[i][0], 100.0) << i;  // small cluster, east
  EXPECT_NEAR(p[0][0], -250.0, 1e-9);  // matrix index 0 is the cluster centre
  EXPECT_NEAR(p[20][0], 250.0, 1e-9);
  EXPECT_GE(MinSpacing(p), 50.0 - 1e-9);
}

TEST(GroundLayout, ASmallClusterAsLargeAsTheSwarmIsRefused) {
  try {
    Of("{count: 5, layout: two_clusters, clusters: {small_count: 5}}");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "layout.yaml: uavs.clusters.small_count: 5 is not allowed, it must be below "
                 "uavs.count (5)");
  }
}

TEST(GroundLayout, TheScenarioLibraryRefersFormationLayoutsToTheEngine) {
  const auto s = scenario::LoadFromString("uavs: {layout: mesh}\n", "m.yaml");
  EXPECT_THROW(scenario::InitialPositions(s), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim::engine
