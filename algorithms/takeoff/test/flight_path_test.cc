#include "swarmsim/takeoff/flight_path.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swarmsim::takeoff {
namespace {

TEST(FlightPath, ThreeSegments) {
  const FlightPath p =
      MakeFlightPath({1, 2, 0}, {31, 42, 30}, {.sa1_height_m = 10, .sa2_below_slot_m = 5});
  EXPECT_EQ(p.vertex[0], (Vec3{1, 2, 0}));
  EXPECT_EQ(p.vertex[1], (Vec3{1, 2, 10}));
  EXPECT_EQ(p.vertex[2], (Vec3{31, 42, 25}));
  EXPECT_EQ(p.vertex[3], (Vec3{31, 42, 30}));
  // 10 m up, diagonal √(30² + 40² + 15²) = 52.2 m, 5 m up.
  EXPECT_NEAR(PathLength(p), 10 + std::sqrt(900.0 + 1600 + 225) + 5, 1e-12);
  EXPECT_EQ(PointAt(p, 0), p.vertex[0]);
  EXPECT_EQ(PointAt(p, 5), (Vec3{1, 2, 5}));
  EXPECT_EQ(PointAt(p, 1e9), p.vertex[3]);
}

TEST(FlightPath, RejectsSlotsTooLow) {
  try {
    MakeFlightPath({0, 0, 0}, {10, 0, 15}, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(
        e.what(),
        "takeoff: slot at z = 15.000000 m is too low for a ground position at z = 0.000000 m: "
        "need slot z >= ground z + sa1_height_m + sa2_below_slot_m");
  }
  EXPECT_THROW(MakeFlightPath({0, 0, 0}, {0, 0, 30}, {.sa1_height_m = -1}), std::invalid_argument);
  const std::vector<Vec3> g{{0, 0, 0}}, a{{0, 0, 30}};
  EXPECT_THROW(MakeFlightPaths(g, a, std::vector<int>{1}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim::takeoff
