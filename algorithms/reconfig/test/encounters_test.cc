// The closest approach of UAVs that fly their stage legs together at one speed.
#include "swarmsim/reconfig/encounters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swarmsim::reconfig {
namespace {

TEST(Encounters, HeadOnUavsMeet) {
  EXPECT_NEAR(SimultaneousMinDistance({-10, 0, 0}, {10, 0, 0}, {10, 0, 0}, {-10, 0, 0}, 3.0), 0.0,
              1e-12);
}

TEST(Encounters, CrossingPathsMissWhenOneArrivesLater) {
  // a reaches the crossing after 10 m, b after 15 m: d² = (t−10)² + (t−15)², minimum at t = 12.5.
  EXPECT_NEAR(SimultaneousMinDistance({-10, 0, 0}, {10, 0, 0}, {0, -15, 0}, {0, 15, 0}, 1.0),
              std::sqrt(12.5), 1e-12);
  // The speed does not matter: both fly at it.
  EXPECT_NEAR(SimultaneousMinDistance({-10, 0, 0}, {10, 0, 0}, {0, -15, 0}, {0, 15, 0}, 7.0),
              std::sqrt(12.5), 1e-12);
}

TEST(Encounters, AUavThatArrivedIsStillInTheWay) {
  // a stops at (1, 0) after 1 s; b flies through it later.
  EXPECT_NEAR(SimultaneousMinDistance({0, 0, 0}, {1, 0, 0}, {10, 0, 0}, {-10, 0, 0}, 1.0), 0.0,
              1e-12);
  // Both held: the distance never changes.
  EXPECT_NEAR(SimultaneousMinDistance({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0}, 1.0), 5.0, 1e-12);
}

TEST(Encounters, LayersKeepSwappingUavsApart) {
  // Two UAVs 10 m apart swap places; one flies Move_XY 5 m higher.
  const Vec3 a{0, 0, 30}, b{10, 0, 30};
  std::vector<UavTarget> plan{{1, 0, b, 0.0}, {0, 1, a, 5.0}};
  const Vec3 start[] = {a, b};
  auto way = StageWaypoints(start, plan);
  EXPECT_EQ(way[1][1].z(), 35.0);
  EXPECT_EQ(way[1][2].x(), 0.0);
  Encounters e = StageEncounters(way, {}, 5.0);
  EXPECT_NEAR(e.min_distance_m[1], 5.0, 1e-12);
  EXPECT_EQ(e.potential_collisions, 0);  // exactly 5 m is not closer than 5 m
  plan[1].dz_m = 4.0;
  way = StageWaypoints(start, plan);
  e = StageEncounters(way, {}, 5.0);
  EXPECT_NEAR(e.min_distance_m[1], 4.0, 1e-12);
  EXPECT_EQ(e.potential_collisions, 1);
  EXPECT_EQ(e.colliding, (std::vector<std::array<int, 2>>{{0, 1}}));
  EXPECT_NEAR(e.min_distance_m[0], 10.0, 1e-12);  // b climbs straight up, 10 m away
}

TEST(Encounters, FewerThanTwoUavsNeverMeet) {
  const Encounters e = StageEncounters({}, {}, 5.0);
  EXPECT_EQ(e.potential_collisions, 0);
  EXPECT_EQ(e.min_distance_m[1], std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace swarmsim::reconfig
