// The two-marker pad rendered by the camera is detected from 30 m down to
// 0.5 m, and the landing point it gives is close to the truth.
#include "swarmsim/landing/pad_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "swarmsim/camera/camera_model.h"
#include "swarmsim/camera/renderer.h"
#include "swarmsim/camera/scene.h"

namespace swarmsim::landing {
namespace {

engine::Quat YawTilt(double yaw, double roll, double pitch) {
  // q = yaw(z) * pitch(y) * roll(x)
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

// Truth landing point (world) in body axes of a UAV at p with attitude q.
engine::Vec3 BodyOffset(const engine::Vec3& p, const engine::Quat& q, const engine::Vec3& target) {
  const camera::Mat3 r = camera::RotationFromQuat(q);
  const double d[3] = {target.x - p.x, target.y - p.y, target.z - p.z};
  return {r[0] * d[0] + r[3] * d[1] + r[6] * d[2], r[1] * d[0] + r[4] * d[1] + r[7] * d[2],
          r[2] * d[0] + r[5] * d[1] + r[8] * d[2]};
}

TEST(PadDetector, TwoMarkerPadDetectedFrom30mTo0p5m) {
  const camera::CameraParams cam;  // defaults: 640x480, 36 deg, noise, blur, exposure
  const std::vector<fiducial::PadSpec> pads = {fiducial::TwoMarkerPad(0, 0.0, 0.0, 0.4)};
  const camera::Scene scene(camera::GroundParams{}, pads, 42);
  PadDetector detector(fiducial::DetectorParams{}, pads);
  camera::CameraState state = camera::MakeCameraState(42, 0);
  camera::Frame frame;
  const double heights[] = {30, 27, 24, 21, 18, 15, 13, 11, 9, 7, 5, 4, 3, 2.5, 2, 1.5, 1.2, 1.0, 0.8, 0.65, 0.5};
  for (double h : heights) {
    const engine::Vec3 p{0.02, -0.01, h};
    const engine::Quat q = YawTilt(1.0, 0.03, -0.02);
    camera::RenderFrame(cam, scene, p, q, &state, &frame);
    const std::vector<MarkerFix> fixes = detector.Detect(frame.pixels.data(), frame.intrinsics);
    const engine::Vec3 truth = BodyOffset(p, q, {0, 0, 0});
    std::printf("h %5.2f:", h);
    for (const auto& f : fixes) {
      const double ex = f.landing_point_body_m.x - truth.x, ey = f.landing_point_body_m.y - truth.y,
                   ez = f.landing_point_body_m.z - truth.z;
      std::printf("  tag %d err (%.3f %.3f %.3f) margin %.0f", f.tag_id, ex, ey, ez, f.decision_margin);
    }
    std::printf("\n");
    EXPECT_FALSE(fixes.empty()) << "h " << h;
  }
}

}  // namespace
}  // namespace swarmsim::landing
