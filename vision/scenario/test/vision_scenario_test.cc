// world.pads and engine.camera of a scenario as the vision types.
#include "swarmsim/vision/vision_scenario.h"

#include <gtest/gtest.h>

#include <numbers>

#include "swarmsim/scenario/catalogue.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::vision {
namespace {

const scenario::Catalogue& WorldAndEngine() {
  static scenario::Catalogue* c = [] {
    auto* catalogue = new scenario::Catalogue;
    catalogue->AddSection("world", world::WorldTable().schema(), "world")
        .AddSection("engine",
                    std::make_shared<params::Schema>(
                        params::Schema().Map("camera", CameraSectionSchema(), "camera")),
                    "engine");
    return catalogue;
  }();
  return *c;
}

constexpr const char* kScenario = R"(
engine:
  camera: {enabled: true, width_px: 320, height_px: 240, hfov_deg: 60, rate_hz: 10, mount_m: [0.1, 0, -0.05]}
world:
  pads:
    - {x_m: 1, y_m: 2}
    - {x_m: -3, y_m: 4, z_m: 0.5, heading_deg: 90, layout: three_marker}
)";

TEST(VisionScenario, PadsGetConsecutiveTagIdsLargestFirstAndTheSmallestAtTheLandingPoint) {
  const auto pads = PadsFromScenario(WorldAndEngine().LoadFromString(kScenario, "pads.yaml"));
  ASSERT_EQ(pads.size(), 2u);
  ASSERT_EQ(pads[0].markers.size(), 2u);
  EXPECT_EQ(pads[0].markers[0].tag_id, 0);
  EXPECT_EQ(pads[0].markers[1].tag_id, 1);
  EXPECT_DOUBLE_EQ(pads[0].x_m, 1.0);
  EXPECT_DOUBLE_EQ(pads[0].y_m, 2.0);
  // The thesis's pad as TwoMarkerPad lays it out.
  const fiducial::PadSpec two = fiducial::TwoMarkerPad(0, 1, 2);
  EXPECT_DOUBLE_EQ(pads[0].markers[0].offset_x_m, two.markers[0].offset_x_m);
  ASSERT_EQ(pads[1].markers.size(), 3u);
  EXPECT_EQ(pads[1].pad_id, 1);
  EXPECT_EQ(pads[1].markers[0].tag_id, 2);
  EXPECT_EQ(pads[1].markers[2].tag_id, 4);
  EXPECT_DOUBLE_EQ(pads[1].markers[2].size_m, 0.06);
  EXPECT_DOUBLE_EQ(pads[1].markers[2].offset_x_m, 0.0);
  // 6 cm marker (outer 7.5 cm), 4 cm gap, 18 cm marker (outer 22.5 cm).
  EXPECT_NEAR(pads[1].markers[1].offset_x_m, -(0.0375 + 0.04 + 0.1125), 1e-12);
  EXPECT_NEAR(pads[1].markers[0].offset_x_m, -(0.19 + 0.1125 + 0.04 + 0.35), 1e-12);
  EXPECT_DOUBLE_EQ(pads[1].z_m, 0.5);
  EXPECT_NEAR(pads[1].yaw_rad, std::numbers::pi / 2, 1e-12);
}

TEST(VisionScenario, CameraKeysBecomeCameraParams) {
  const camera::CameraParams c =
      CameraParamsFromScenario(WorldAndEngine().LoadFromString(kScenario, "cam.yaml"));
  EXPECT_EQ(c.width_px, 320);
  EXPECT_EQ(c.height_px, 240);
  EXPECT_DOUBLE_EQ(c.hfov_deg, 60.0);
  EXPECT_DOUBLE_EQ(c.rate_hz, 10.0);
  EXPECT_DOUBLE_EQ(c.mount_x_m, 0.1);
  EXPECT_DOUBLE_EQ(c.mount_z_m, -0.05);
  EXPECT_DOUBLE_EQ(c.noise_sigma_grey, 2.0);  // default
}

TEST(VisionScenario, MarkerSizesMustDecrease) {
  const auto bad = WorldAndEngine().LoadFromString(
      "world: {pads: [{x_m: 0, y_m: 0, big_size_m: 0.1}]}", "bad.yaml");
  try {
    PadsFromScenario(bad);
    FAIL() << "accepted a big marker smaller than the small one";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "pad 0: marker sizes must decrease (largest first)");
  }
}

}  // namespace
}  // namespace swarmsim::vision
