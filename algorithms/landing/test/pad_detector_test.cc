// The two-marker pad rendered by the camera is detected from 30 m down to
// 0.5 m, and the landing point it gives is close to the truth.
#include "swarmsim/landing/pad_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "swarmsim/camera/camera_model.h"
#include "swarmsim/camera/renderer.h"
#include "swarmsim/camera/scene.h"
#include "swarmsim/core/angles.h"

namespace swarmsim::landing {
namespace {

// q = yaw(z) * pitch(y) * roll(x) [rad].
Quat YawTilt(double yaw, double roll, double pitch) {
  return YawRotation(yaw) * Quat(Eigen::AngleAxisd(pitch, Vec3::UnitY())) *
         Quat(Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

// Truth landing point (world) in body axes of a UAV at p with attitude q.
Vec3 BodyOffset(const Vec3& p, const Quat& q, const Vec3& target) {
  return q.conjugate() * (target - p);
}

// Default camera (640x480, 45 deg HFOV, noise, blur, exposure changes), the
// UAV 1-2 cm off the small marker's centre, small tilt, three pad headings
// (45 deg is the worst case for fitting the small marker at 0.5 m).
// Bounds on the landing point from the smallest detected marker:
// horizontal <= 5 mm + 0.2 % of the height, vertical <= 1 cm + 6 % of the height.
TEST(PadDetector, TwoMarkerPadDetectedFrom30mTo0p5m) {
  const camera::CameraParams cam;
  const double heights[] = {30, 27, 24,  21, 18,  15,  13,  11,  9,    7,  5,
                            4,  3,  2.5, 2,  1.5, 1.2, 1.0, 0.8, 0.65, 0.5};
  double worst_h = 0, worst_h_at = 0, worst_z_rel = 0, worst_z_at = 0;
  int frames = 0;
  for (double pad_yaw : {0.0, 0.4, kPi / 4}) {
    const std::vector<fiducial::PadSpec> pads = {fiducial::TwoMarkerPad(0, Vec3::Zero(), pad_yaw),
                                                 fiducial::TwoMarkerPad(1, {6.0, 2.0, 0.0}, 1.0)};
    const camera::Scene scene(camera::GroundParams{}, pads, 42);
    PadDetector detector(fiducial::DetectorParams{}, pads);
    camera::CameraState state = camera::MakeCameraState(42, 0);
    camera::Frame frame;
    for (double h : heights) {
      const Vec3 p(0.02, -0.01, h);
      const Quat q = YawTilt(1.0, 0.03, -0.02);
      camera::RenderFrame(cam, scene, p, q, &state, &frame);
      ++frames;
      const std::vector<MarkerFix> fixes = detector.Detect(frame.pixels.data(), frame.intrinsics);
      bool big = false, small = false;
      for (const auto& f : fixes) big |= f.tag_id == 0, small |= f.tag_id == 1;
      if (h >= 15) {
        EXPECT_TRUE(big) << "h " << h << " yaw " << pad_yaw;
      }
      if (h <= 2.5) {
        EXPECT_TRUE(small) << "h " << h << " yaw " << pad_yaw;
      }
      const int i = SelectSmallestMarker(fixes, 0);
      ASSERT_GE(i, 0) << "nothing detected at h " << h << " pad yaw " << pad_yaw;
      EXPECT_EQ(fixes[i].pad_id, 0);
      const Vec3 error = fixes[i].landing_point_body_m - BodyOffset(p, q, Vec3::Zero());
      const double eh = NormXy(error);
      const double ez = std::abs(error.z());
      EXPECT_LE(eh, 0.005 + 0.002 * h) << "h " << h << " tag " << fixes[i].tag_id;
      EXPECT_LE(ez, 0.01 + 0.06 * h) << "h " << h << " tag " << fixes[i].tag_id;
      if (eh > worst_h) worst_h = eh, worst_h_at = h;
      if (ez / h > worst_z_rel) worst_z_rel = ez / h, worst_z_at = h;
    }
  }
  std::printf(
      "%d frames: worst horizontal error %.4f m (at %.1f m), worst vertical %.2f %% of height (at "
      "%.1f m)\n",
      frames, worst_h, worst_h_at, 100 * worst_z_rel, worst_z_at);
}

TEST(PadDetector, SelectsSmallestMarkerOfTheTargetPad) {
  std::vector<MarkerFix> fixes(3);
  fixes[0].pad_id = 0, fixes[0].tag_id = 0, fixes[0].size_m = 0.56;
  fixes[1].pad_id = 0, fixes[1].tag_id = 1, fixes[1].size_m = 0.18;
  fixes[2].pad_id = 1, fixes[2].tag_id = 2, fixes[2].size_m = 0.56;
  EXPECT_EQ(SelectSmallestMarker(fixes, 0), 1);
  EXPECT_EQ(SelectSmallestMarker(fixes, 1), 2);
  EXPECT_EQ(SelectSmallestMarker(fixes, -1), 1);
  EXPECT_EQ(SelectSmallestMarker(fixes, 5), -1);
  EXPECT_EQ(SelectSmallestMarker({}, -1), -1);
}

TEST(PadDetector, RejectsPadsOfAnotherFamilyAndReusedTags) {
  std::vector<fiducial::PadSpec> pads = {fiducial::TwoMarkerPad(0, Vec3::Zero())};
  pads[0].family = fiducial::FamilyId::kTagCustom48h12;
  try {
    PadDetector d(fiducial::DetectorParams{}, pads);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "pad 0: family tagCustom48h12; allowed: the detector's family tag36h11");
  }
  pads = {fiducial::TwoMarkerPad(0, Vec3::Zero()), fiducial::TwoMarkerPad(0, {3, 0, 0})};
  EXPECT_THROW(PadDetector(fiducial::DetectorParams{}, pads), std::invalid_argument);
}

TEST(PadDetector, DetectedCornersMatchTheProjection) {
  camera::CameraParams cam;
  cam.noise_sigma_grey = 0.0;
  cam.blur_sigma_px = 0.0;
  cam.exposure_step = 0.0;
  fiducial::PadSpec pad;
  pad.position_m = {0.3, -0.2, 0.0};
  pad.yaw_rad = 0.5;
  pad.markers = {{9, 0.56, Vec2::Zero()}};
  const camera::Scene scene(camera::GroundParams{}, {pad}, 3);
  camera::CameraState st = camera::MakeCameraState(3, 0);
  camera::Frame f;
  const Vec3 p(0, 0, 5);
  const Quat q = YawTilt(0.2, 0.05, 0.04);
  camera::RenderFrame(cam, scene, p, q, &st, &f);
  fiducial::TagDetector det(fiducial::DetectorParams{}, {{9, 0.56}});
  const auto obs = det.Detect(f.pixels.data(), 640, 480, 640, f.intrinsics);
  ASSERT_EQ(obs.size(), 1u);
  const camera::CameraPose pose = camera::CameraPoseOf(cam, p, q);
  Vec2 mean = Vec2::Zero();
  double worst = 0;
  for (const Vec2& corner : obs[0].corners_px) {
    Vec2 nearest = Vec2::Constant(1e9);
    for (int i = 0; i < 4; ++i) {
      const Vec2 on_pad((i == 0 || i == 3) ? -0.28 : 0.28, i < 2 ? -0.28 : 0.28);
      Vec3 world;
      world << fiducial::PadToWorld(pad, on_pad), 0.0;
      const std::optional<Vec2> uv = camera::ProjectWorldPoint(pose, f.intrinsics, world);
      ASSERT_TRUE(uv.has_value());
      if ((corner - *uv).norm() < nearest.norm()) nearest = corner - *uv;
    }
    mean += nearest / 4;
    worst = std::max(worst, nearest.norm());
  }
  std::printf("AprilTag corner - projection: mean (%.3f, %.3f) px, worst %.3f px\n", mean.x(),
              mean.y(), worst);
  EXPECT_LT(worst, 0.5);
}

}  // namespace
}  // namespace swarmsim::landing
