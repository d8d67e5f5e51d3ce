#include "swarmsim/world/footprint.h"

#include <gtest/gtest.h>

namespace swarmsim::world {
namespace {

TEST(Footprint, InsideAConcavePolygon) {
  Building l;  // an L: the square [0, 10]^2 without its north-east quarter
  l.footprint_m = {{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {0, 10}};
  EXPECT_TRUE(InFootprint(l, {2, 8}));
  EXPECT_TRUE(InFootprint(l, {8, 2}));
  EXPECT_FALSE(InFootprint(l, {8, 8}));
  EXPECT_FALSE(InFootprint(l, {-1, 2}));
}

}  // namespace
}  // namespace swarmsim::world
