// engine.camera declared once: its keys bind to CameraParams, its defaults are
// the struct's, bad values are named; the derived frame period and view.
#include "swarmsim/camera/camera_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "swarmsim/core/angles.h"

namespace swarmsim::camera {
namespace {

CameraSection Parse(const std::string& yaml) {
  return CameraTable().Parse(params::ParseYaml(yaml, "cam.yaml"), {"cam.yaml", "engine.camera"});
}

TEST(CameraTable, KeysBecomeCameraParams) {
  const CameraSection s = Parse(
      "{enabled: true, trigger: always, start_s: 2.5, width_px: 320, height_px: 240, hfov_deg: "
      "60, rate_hz: 10, mount_m: [0.1, 0, -0.05]}");
  EXPECT_TRUE(s.enabled);
  EXPECT_EQ(s.trigger, CameraTrigger::kAlways);
  EXPECT_EQ(s.start_ns, 2'500'000'000);
  EXPECT_EQ(s.camera.width_px, 320);
  EXPECT_EQ(s.camera.height_px, 240);
  EXPECT_DOUBLE_EQ(s.camera.hfov_deg, 60.0);
  EXPECT_DOUBLE_EQ(s.camera.rate_hz, 10.0);
  EXPECT_EQ(s.camera.mount_m, Vec3(0.1, 0, -0.05));
  EXPECT_DOUBLE_EQ(s.camera.noise_sigma_grey, 2.0);  // default
}

TEST(CameraTable, DefaultsAreTheStructs) {
  const CameraSection parsed = Parse("{}");
  const CameraSection built;
  EXPECT_EQ(YAML::Dump(CameraTable().Emit(parsed)), YAML::Dump(CameraTable().Emit(built)));
  EXPECT_FALSE(parsed.enabled);
  EXPECT_EQ(parsed.trigger, CameraTrigger::kOnRequest);
  EXPECT_EQ(parsed.camera.width_px, built.camera.width_px);
  EXPECT_DOUBLE_EQ(parsed.camera.sun_azimuth_deg, built.camera.sun_azimuth_deg);
}

TEST(CameraTable, BadValuesAreNamedWithTheirLine) {
  try {
    Parse("enabled: true\nhfov_deg: 170\ntrigger: sometimes\n");
    FAIL();
  } catch (const params::ValidationError& e) {
    EXPECT_EQ(e.errors(),
              (std::vector<std::string>{
                  "cam.yaml:3: engine.camera.trigger: 'sometimes' is not one of: on_request, "
                  "always",
                  "cam.yaml:2: engine.camera.hfov_deg: 170 is out of range [5, 120]"}));
  }
}

TEST(CameraParams, InvalidFieldIsNamed) {
  CameraParams cam;
  cam.hfov_deg = 170;
  cam.max_supersample = 9;
  try {
    ValidateCameraParams(cam);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "camera.hfov_deg: 170 is out of range [5, 120]; camera.max_supersample: 9 is out "
                 "of range [1, 8]");
  }
  EXPECT_NO_THROW(ValidateCameraParams(CameraParams{}));
}

TEST(CameraParams, FramePeriodAndShortSideView) {
  EXPECT_EQ(FramePeriodNs(CameraParams{}), 66'666'667);
  CameraParams five_hz;
  five_hz.rate_hz = 5;
  EXPECT_EQ(FramePeriodNs(five_hz), 200'000'000);
  // 640 x 480 at 45 deg: the shorter side sees 34.5 deg.
  EXPECT_NEAR(TanHalfShortFov(CameraParams{}), 0.75 * std::tan(DegToRad(22.5)), 1e-15);
  EXPECT_NEAR(2 * RadToDeg(std::atan(TanHalfShortFov(CameraParams{}))), 34.5, 0.05);
}

}  // namespace
}  // namespace swarmsim::camera
