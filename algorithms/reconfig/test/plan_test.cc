// The analysis phase (thesis §7.1.1) and the approaches A-D (§7.1.2): which
// slots and layers the master hands out.
#include "swarmsim/reconfig/plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "swarmsim/formation/formation.h"
#include "swarmsim/reconfig/sectors.h"

namespace swarmsim::reconfig {
namespace {

using formation::Shape;

std::vector<Vec3> Formation(Shape shape, int n, double altitude_m = 30.0) {
  return formation::MakeFormation(
      {.shape = shape, .count = n, .min_distance_m = 10.0, .altitude_m = altitude_m});
}

double TotalHorizontal(const std::vector<Vec3>& start, const std::vector<UavTarget>& plan) {
  double sum = 0;
  for (std::size_t i = 0; i < start.size(); ++i) {
    sum += std::hypot(plan[i].target_m.x() - start[i].x(), plan[i].target_m.y() - start[i].y());
  }
  return sum;
}

TEST(Plan, ApproachesCombineSlotsAndLayersAsInTheThesis) {
  EXPECT_FALSE(IntelligentPositions(Approach::kA));
  EXPECT_FALSE(AltitudeLayers(Approach::kA));
  EXPECT_TRUE(AltitudeLayers(Approach::kB));
  EXPECT_TRUE(IntelligentPositions(Approach::kC));
  EXPECT_FALSE(AltitudeLayers(Approach::kC));
  EXPECT_TRUE(IntelligentPositions(Approach::kD));
  EXPECT_TRUE(AltitudeLayers(Approach::kD));
  EXPECT_EQ(ApproachNames().Find("B"), Approach::kB);
  EXPECT_EQ(ApproachNames().Joined(), "A, B, C, D");
}

TEST(Plan, KmaSlotsAreAPermutationWithTheLeastTravelAndLayersFollowTheSectors) {
  const auto start = Formation(Shape::kLinear, 9), slots = Formation(Shape::kMesh, 9);
  const auto d = PlanReconfiguration(start, slots, {.approach = Approach::kD});
  std::vector<int> used;
  for (std::size_t i = 0; i < d.size(); ++i) {
    used.push_back(d[i].slot);
    EXPECT_EQ(d[i].target_m.x(), slots[static_cast<std::size_t>(d[i].slot)].x());
    EXPECT_EQ(d[i].target_m.z(), start[i].z());  // the slot at the UAV's own altitude
    EXPECT_EQ(d[i].sector, SectorOf(start[i], d[i].target_m, 3));
    EXPECT_EQ(d[i].dz_m, LayerOffset(d[i].sector, 5.0));
  }
  std::sort(used.begin(), used.end());
  for (int s = 0; s < 9; ++s) EXPECT_EQ(used[static_cast<std::size_t>(s)], s);
  const double kma = TotalHorizontal(start, d);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto a = PlanReconfiguration(start, slots, {.approach = Approach::kA, .seed = seed});
    EXPECT_LE(kma, TotalHorizontal(start, a) + 1e-9) << "seed " << seed;
    for (const UavTarget& u : a) EXPECT_EQ(u.dz_m, 0.0);
  }
  // C: the same slots as D, one altitude.
  const auto c = PlanReconfiguration(start, slots, {.approach = Approach::kC});
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c[i].slot, d[i].slot);
    EXPECT_EQ(c[i].dz_m, 0.0);
  }
}

TEST(Plan, RandomSlotsDependOnlyOnTheSeed) {
  const auto start = Formation(Shape::kLinear, 9), slots = Formation(Shape::kCircle, 9);
  auto slots_of = [&](std::uint64_t seed) {
    std::vector<int> out;
    for (const auto& u :
         PlanReconfiguration(start, slots, {.approach = Approach::kB, .seed = seed})) {
      out.push_back(u.slot);
    }
    return out;
  };
  EXPECT_EQ(slots_of(3), slots_of(3));
  EXPECT_NE(slots_of(3), slots_of(4));
}

TEST(Plan, GnssNoiseWithinTheGridDoesNotChangeTheSlots) {
  const auto start = Formation(Shape::kLinear, 9), slots = Formation(Shape::kMesh, 9);
  auto slots_of = [&](const std::vector<Vec3>& seen, double grid) {
    std::vector<int> out;
    for (const auto& u : PlanReconfiguration(seen, slots, {.position_grid_m = grid}))
      out.push_back(u.slot);
    return out;
  };
  const auto nominal = slots_of(start, 1.0);
  EXPECT_EQ(nominal, slots_of(start, 0.0));
  // Errors of up to 0.3 m per axis, as a hovering swarm's estimates drift.
  bool exact_changed = false;
  for (int k = 0; k < 20; ++k) {
    std::vector<Vec3> seen = start;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      seen[i].x() += 0.3 * std::sin(1.7 * static_cast<double>(k * 9 + static_cast<int>(i)));
      seen[i].y() += 0.3 * std::cos(2.3 * static_cast<double>(k * 9 + static_cast<int>(i)));
    }
    EXPECT_EQ(slots_of(seen, 1.0), nominal) << "draw " << k;
    exact_changed = exact_changed || slots_of(seen, 0.0) != nominal;
  }
  EXPECT_TRUE(exact_changed);  // without the grid the noise picks other, equally short assignments
}

TEST(Plan, StageWaypointsClimbCrossAndDescend) {
  const Vec3 start[] = {{0, 0, 30}};
  const UavTarget plan[] = {{0, 1, {10, 20, 30}, 10.0}};
  const auto way = StageWaypoints(start, plan);
  EXPECT_EQ(way[0][1], (Vec3{0, 0, 40}));
  EXPECT_EQ(way[0][2], (Vec3{10, 20, 40}));
  EXPECT_EQ(way[0][3], (Vec3{10, 20, 30}));
}

TEST(Plan, BadInputIsRejectedWithTheReason) {
  const auto start = Formation(Shape::kLinear, 3), slots = Formation(Shape::kMesh, 4);
  EXPECT_THROW(PlanReconfiguration(start, slots, {}), std::invalid_argument);
  try {
    PlanReconfiguration(start, start, {.sectors = 0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sectors: 0 is not > 0");
  }
  EXPECT_THROW(PlanReconfiguration(start, start, {.sector_offset_m = 0.0}), std::invalid_argument);
  EXPECT_THROW(PlanReconfiguration(start, start, {.position_grid_m = -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim::reconfig
