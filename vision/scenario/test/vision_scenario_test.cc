// world.pads and engine.camera of a scenario as the vision types.
#include "swarmsim/vision/vision_scenario.h"

#include <gtest/gtest.h>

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

TEST(VisionScenario, CameraKeysBecomeCameraParams) {
  const camera::CameraParams c =
      CameraParamsFromScenario(WorldAndEngine().LoadFromString(kScenario, "cam.yaml"));
  EXPECT_EQ(c.width_px, 320);
  EXPECT_EQ(c.height_px, 240);
  EXPECT_DOUBLE_EQ(c.hfov_deg, 60.0);
  EXPECT_DOUBLE_EQ(c.rate_hz, 10.0);
  EXPECT_DOUBLE_EQ(c.mount_m.x(), 0.1);
  EXPECT_DOUBLE_EQ(c.mount_m.z(), -0.05);
  EXPECT_DOUBLE_EQ(c.noise_sigma_grey, 2.0);  // default
}

}  // namespace
}  // namespace swarmsim::vision
