// Algorithm 7.1 (thesis §7.1.1): the direction sector of a move, its boundaries,
// and the altitude of each sector's layer.
#include "swarmsim/reconfig/sectors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarmsim::reconfig {
namespace {

TEST(Sectors, DirectionPicksTheSectorCounterClockwiseFromEast) {
  const Vec3 o{10, 20, 30};
  EXPECT_EQ(SectorOf(o, {20, 20, 30}, 4), 0);           // east
  EXPECT_EQ(SectorOf(o, {10, 30, 30}, 4), 1);           // north: α = π/2 opens sector 1
  EXPECT_EQ(SectorOf(o, {0, 20, 30}, 4), 2);            // west
  EXPECT_EQ(SectorOf(o, {20, 10, 30}, 4), 3);           // south-east: α = 7π/4
  EXPECT_EQ(SectorOf(o, {11, 21, 0}, 3), 0);            // 45°, altitude ignored
  EXPECT_EQ(SectorOf(o, {9, 21, 30}, 3), 1);            // 135°
  EXPECT_EQ(SectorOf(o, {9, 19, 30}, 3), 1);            // 225°
  EXPECT_EQ(SectorOf(o, {11, 19, 30}, 3), 2);           // 315°
  EXPECT_EQ(SectorOf(o, {10, 20, 50}, 3), 0);           // no horizontal move
  EXPECT_EQ(SectorOf(o, {20, 20 - 1e-300, 30}, 3), 0);  // α rounds to 2π: wraps to 0
  EXPECT_EQ(SectorOf(o, {20, 20 - 1e-9, 30}, 3), 2);    // just below east
  EXPECT_EQ(SectorOf(o, {0, 10, 30}, 1), 0);            // one sector holds everything
}

TEST(Sectors, EveryUavOfASwarmGetsItsSector) {
  const Vec3 start[] = {{0, 0, 0}, {0, 0, 0}, {5, 5, 0}};
  const Vec3 target[] = {{1, 0, 0}, {-1, -1, 0}, {5, 6, 0}};
  EXPECT_EQ(Sectors(start, target, 2), (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(Sectors(start, target, 8), (std::vector<int>{0, 5, 2}));
}

TEST(Sectors, BadInputIsRejectedWithTheReason) {
  try {
    SectorOf(Vec3::Zero(), {1, 0, 0}, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sectors: 0 is not > 0");
  }
  const Vec3 one[] = {{0, 0, 0}};
  try {
    Sectors(one, {}, 3);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sectors: 1 start positions but 0 targets");
  }
}

TEST(Sectors, LayersClimbOneOffsetPerSectorAboveTheFirst) {
  EXPECT_DOUBLE_EQ(LayerOffset(0, 5.0), 5.0);
  EXPECT_DOUBLE_EQ(LayerOffset(1, 5.0), 10.0);
  EXPECT_DOUBLE_EQ(LayerOffset(2, 5.0), 15.0);  // thesis eq. 7.1: D = 3 sectors × 5 m
}

}  // namespace
}  // namespace swarmsim::reconfig
