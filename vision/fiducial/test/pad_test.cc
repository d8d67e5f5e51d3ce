// Pad layouts: the thesis's two-marker pad, world.pads as PadSpecs (tag ids in
// list order, largest first, the smallest at the landing point), pad boards.
#include "swarmsim/fiducial/pad.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "swarmsim/core/angles.h"

namespace swarmsim::fiducial {
namespace {

TEST(Pad, TwoMarkerPadIsThesisLayout) {
  const PadSpec pad = TwoMarkerPad(3, {10.0, -2.0, 0.0});
  ASSERT_EQ(pad.markers.size(), 2u);
  EXPECT_EQ(pad.markers[0].tag_id, 6);
  EXPECT_EQ(pad.markers[1].tag_id, 7);
  EXPECT_DOUBLE_EQ(pad.markers[0].size_m, 0.56);
  EXPECT_DOUBLE_EQ(pad.markers[1].size_m, 0.18);
  // Outer rings 0.70 m and 0.225 m wide, 4 cm apart.
  EXPECT_NEAR(pad.markers[0].offset_m.x(), -(0.35 + 0.04 + 0.1125), 1e-12);
  EXPECT_EQ(pad.markers[1].offset_m, Vec2::Zero());
}

TEST(Pad, WorldPadsGetConsecutiveTagIdsLargestFirstAndTheSmallestAtTheLandingPoint) {
  world::PadParams two;
  two.x_m = 1;
  two.y_m = 2;
  world::PadParams three;
  three.x_m = -3;
  three.y_m = 4;
  three.z_m = 0.5;
  three.heading_deg = 90;
  three.layout = world::PadLayout::kThreeMarker;
  const std::vector<PadSpec> pads = PadsOf({two, three});
  ASSERT_EQ(pads.size(), 2u);
  ASSERT_EQ(pads[0].markers.size(), 2u);
  EXPECT_EQ(pads[0].markers[0].tag_id, 0);
  EXPECT_EQ(pads[0].markers[1].tag_id, 1);
  EXPECT_EQ(pads[0].position_m, Vec3(1.0, 2.0, 0.0));
  // The thesis's pad as TwoMarkerPad lays it out.
  EXPECT_DOUBLE_EQ(pads[0].markers[0].offset_m.x(),
                   TwoMarkerPad(0, {1, 2, 0}).markers[0].offset_m.x());
  ASSERT_EQ(pads[1].markers.size(), 3u);
  EXPECT_EQ(pads[1].pad_id, 1);
  EXPECT_EQ(pads[1].markers[0].tag_id, 2);
  EXPECT_EQ(pads[1].markers[2].tag_id, 4);
  EXPECT_DOUBLE_EQ(pads[1].markers[2].size_m, 0.06);
  EXPECT_DOUBLE_EQ(pads[1].markers[2].offset_m.x(), 0.0);
  // 6 cm marker (outer 7.5 cm), 4 cm gap, 18 cm marker (outer 22.5 cm).
  EXPECT_NEAR(pads[1].markers[1].offset_m.x(), -(0.0375 + 0.04 + 0.1125), 1e-12);
  EXPECT_NEAR(pads[1].markers[0].offset_m.x(), -(0.19 + 0.1125 + 0.04 + 0.35), 1e-12);
  EXPECT_DOUBLE_EQ(pads[1].position_m.z(), 0.5);
  EXPECT_NEAR(pads[1].yaw_rad, kPi / 2, 1e-12);
}

TEST(Pad, MarkerSizesMustDecrease) {
  world::PadParams bad;
  bad.big_size_m = 0.1;
  try {
    PadsOf({bad});
    FAIL() << "accepted a big marker smaller than the small one";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "pad 0: marker sizes must decrease (largest first)");
  }
}

// The board of the two-marker pad spans both outer rings plus the 5 cm margin:
// along x from -(0.5025 + 0.35 + 0.05) to 0.1125 + 0.05, across +-(0.35 + 0.05).
TEST(Pad, BoardSpansTheOuterRingsAndTheMargin) {
  const PadSpec pad = TwoMarkerPad(0, {2.0, 1.0, 0.0}, DegToRad(90));
  const PadBoard board = BoardOf(pad);
  EXPECT_NEAR(board.center_m.x() - board.half_size_m.x(), -0.9025, 1e-12);
  EXPECT_NEAR(board.center_m.x() + board.half_size_m.x(), 0.1625, 1e-12);
  EXPECT_NEAR(board.half_size_m.y(), 0.40, 1e-12);
  // Turned by 90 degrees: the pad's -x points south.
  EXPECT_TRUE(OnBoard(pad, {2.0, 1.0}));
  EXPECT_TRUE(OnBoard(pad, {2.0, 1.0 - 0.90}));
  EXPECT_FALSE(OnBoard(pad, {2.0, 1.0 - 0.91}));
  EXPECT_TRUE(OnBoard(pad, {2.39, 0.5}));
  EXPECT_FALSE(OnBoard(pad, {2.41, 0.5}));
  EXPECT_FALSE(OnBoard(pad, {2.0, 1.17}));
  EXPECT_TRUE((PadToWorld(pad, {-1.0, 0.0}) - Vec2(2.0, 0.0)).norm() < 1e-12);
}

}  // namespace
}  // namespace swarmsim::fiducial
