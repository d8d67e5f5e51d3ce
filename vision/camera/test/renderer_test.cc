// Renderer geometry (marker corners where the pinhole model puts them, nadir
// and tilted), determinism, and the image effects.
#include "swarmsim/camera/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "swarmsim/camera/camera_model.h"
#include "swarmsim/camera/scene.h"
#include "swarmsim/core/angles.h"

namespace swarmsim::camera {
namespace {

// Attitude yaw (z), then pitch (y), then roll (x) [rad].
Quat YawPitchRoll(double yaw, double pitch, double roll) {
  return YawRotation(yaw) * Quat(Eigen::AngleAxisd(pitch, Vec3::UnitY())) *
         Quat(Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

CameraParams CleanCamera() {
  CameraParams p;
  p.noise_sigma_grey = 0.0;
  p.blur_sigma_px = 0.0;
  p.exposure_step = 0.0;
  return p;
}

// A pad with one 0.56 m marker centred on (x, y).
fiducial::PadSpec OneMarkerPad(double x, double y, double yaw) {
  fiducial::PadSpec pad;
  pad.position_m = {x, y, 0.0};
  pad.yaw_rad = yaw;
  pad.markers = {{5, 0.56, Vec2::Zero()}};
  return pad;
}

// World corners of the black border of that marker (size 0.56 m).
std::array<Vec3, 4> BorderCorners(const fiducial::PadSpec& pad) {
  std::array<Vec3, 4> out;
  const double h = 0.28;
  const Vec2 corners[4] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  for (int i = 0; i < 4; ++i) out[i] << fiducial::PadToWorld(pad, corners[i]), 0.0;
  return out;
}

double Bilinear(const Frame& f, double u, double v) {
  const int w = f.intrinsics.width_px;
  const int x = static_cast<int>(std::floor(u)), y = static_cast<int>(std::floor(v));
  const double a = u - x, b = v - y;
  auto at = [&](int xx, int yy) { return static_cast<double>(f.pixels[yy * w + xx]); };
  return (1 - b) * ((1 - a) * at(x, y) + a * at(x + 1, y)) +
         b * ((1 - a) * at(x, y + 1) + a * at(x + 1, y + 1));
}

// Measures the image corners of the black border: sub-pixel edge points along
// each projected edge (50 % crossing between the white ring and the black
// border), a least-squares line per edge, intersections of adjacent lines.
std::array<Vec2, 4> MeasureCorners(const Frame& f, const std::array<Vec2, 4>& guess) {
  const double mid = (0.92 + 0.06) / 2 * 255.0;
  double line[4][3];  // a u + b v = c
  for (int e = 0; e < 4; ++e) {
    const auto& p0 = guess[e];
    const auto& p1 = guess[(e + 1) % 4];
    double du = p1[0] - p0[0], dv = p1[1] - p0[1];
    const double len = std::hypot(du, dv);
    du /= len, dv /= len;
    const double nu = -dv, nv = du;  // normal
    std::vector<std::array<double, 2>> pts;
    for (int k = 2; k <= 18; ++k) {
      const double t = k / 20.0;
      const double bu = p0[0] + t * (p1[0] - p0[0]), bv = p0[1] + t * (p1[1] - p0[1]);
      // Which side is black: sample both.
      const double sgn =
          Bilinear(f, bu + 3 * nu, bv + 3 * nv) < Bilinear(f, bu - 3 * nu, bv - 3 * nv) ? 1 : -1;
      double prev = Bilinear(f, bu - sgn * 4 * nu, bv - sgn * 4 * nv);
      for (double sdist = -4.0 + 0.02; sdist <= 4.0; sdist += 0.02) {
        const double cur = Bilinear(f, bu + sgn * sdist * nu, bv + sgn * sdist * nv);
        if (prev >= mid && cur < mid) {
          const double frac = (prev - mid) / (prev - cur);
          const double s = sdist - 0.02 + 0.02 * frac;
          pts.push_back({bu + sgn * s * nu, bv + sgn * s * nv});
          break;
        }
        prev = cur;
      }
    }
    EXPECT_GE(pts.size(), 10u);
    double mu = 0, mv = 0;
    for (auto& p : pts) mu += p[0], mv += p[1];
    mu /= pts.size(), mv /= pts.size();
    double suu = 0, suv = 0, svv = 0;
    for (auto& p : pts) {
      suu += (p[0] - mu) * (p[0] - mu), suv += (p[0] - mu) * (p[1] - mv),
          svv += (p[1] - mv) * (p[1] - mv);
    }
    // Normal = eigenvector of the smallest eigenvalue of the scatter matrix.
    const double ang = 0.5 * std::atan2(2 * suv, suu - svv);  // direction of the line
    const double a = -std::sin(ang), b = std::cos(ang);
    line[e][0] = a, line[e][1] = b, line[e][2] = a * mu + b * mv;
  }
  std::array<Vec2, 4> out;
  for (int i = 0; i < 4; ++i) {
    const double* l1 = line[(i + 3) % 4];
    const double* l2 = line[i];
    Eigen::Matrix2d a;
    a << l1[0], l1[1], l2[0], l2[1];
    out[i] = a.inverse() * Vec2(l1[2], l2[2]);
  }
  return out;
}

// Body position at `height` m whose optical axis (attitude q) passes through `target`.
Vec3 LookingAt(const Quat& q, const Vec3& target, double height) {
  const Vec3 axis = q * -Vec3::UnitZ();  // body -z in world
  return target - height / -axis.z() * axis;
}

double MaxCornerErrorPx(const CameraParams& cam, const Vec3& p, const Quat& q,
                        const fiducial::PadSpec& pad) {
  const Scene scene(GroundParams{}, {pad}, 1);
  CameraState st = MakeCameraState(1, 0);
  Frame f;
  RenderFrame(cam, scene, p, q, &st, &f);
  const CameraPose pose = CameraPoseOf(cam, p, q);
  std::array<Vec2, 4> proj;
  const auto corners = BorderCorners(pad);
  for (int i = 0; i < 4; ++i) {
    const std::optional<Vec2> uv = ProjectWorldPoint(pose, f.intrinsics, corners[i]);
    EXPECT_TRUE(uv.has_value());
    proj[i] = uv.value_or(Vec2::Zero());
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(proj[i].x() > 5 && proj[i].x() < f.intrinsics.width_px - 6 && proj[i].y() > 5 &&
                proj[i].y() < f.intrinsics.height_px - 6)
        << "corner " << i << " at (" << proj[i].transpose() << ") is not in the image";
  }
  const auto meas = MeasureCorners(f, proj);
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) worst = std::max(worst, (meas[i] - proj[i]).norm());
  std::printf("max corner error %.3f px\n", worst);
  return worst;
}

TEST(CameraModel, NadirProjectionIsThePinholeFormula) {
  const CameraParams cam;
  const fiducial::Intrinsics k = MakeIntrinsics(cam);
  EXPECT_NEAR(k.fx, 320.0 / std::tan(DegToRad(22.5)), 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
  // Nadir, yaw 0 (nose east): image up = east, image right = south.
  const CameraPose pose = CameraPoseOf(cam, {10, 20, 5}, Quat::Identity());
  const std::optional<Vec2> uv = ProjectWorldPoint(pose, k, {11.0, 19.5, 0.0});
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), k.cx + k.fx * 0.5 / 5.0, 1e-9);
  EXPECT_NEAR(uv->y(), k.cy - k.fy * 1.0 / 5.0, 1e-9);
  EXPECT_FALSE(ProjectWorldPoint(pose, k, {10, 20, 6}).has_value());  // above the camera
}

TEST(Renderer, MarkerCornersWherePinholeSaysNadir) {
  const fiducial::PadSpec pad = OneMarkerPad(0.7, -0.4, 0.3);
  EXPECT_LT(MaxCornerErrorPx(CleanCamera(), {0, 0, 6}, Quat::Identity(), pad), 1.0);
  EXPECT_LT(MaxCornerErrorPx(CleanCamera(), {0.2, 0.1, 15}, YawPitchRoll(2.0, 0, 0), pad), 1.0);
}

TEST(Renderer, MarkerCornersWherePinholeSaysTilted) {
  const fiducial::PadSpec pad = OneMarkerPad(1.5, 2.0, -0.8);
  const Quat q1 = YawPitchRoll(0.7, DegToRad(-15), DegToRad(10));
  EXPECT_LT(MaxCornerErrorPx(CleanCamera(), LookingAt(q1, {1.3, 2.1, 0}, 8), q1, pad), 1.0);
  const Quat q2 = YawPitchRoll(-2.0, DegToRad(25), DegToRad(-20));
  EXPECT_LT(MaxCornerErrorPx(CleanCamera(), LookingAt(q2, {1.6, 1.9, 0}, 4), q2, pad), 1.0);
  const Quat q3 = YawPitchRoll(2.5, DegToRad(35), 0);  // the autopilot's tilt limit
  EXPECT_LT(MaxCornerErrorPx(CleanCamera(), LookingAt(q3, {1.5, 2.0, 0}, 12), q3, pad), 1.0);
}

TEST(Renderer, SameSeedSameBytesOtherSeedOtherBytes) {
  const std::vector<fiducial::PadSpec> pads = {fiducial::TwoMarkerPad(0, {0, 0, 0}),
                                               fiducial::TwoMarkerPad(1, {3, 1, 0})};
  CameraParams cam;
  cam.shadow = true;
  auto render = [&](std::uint64_t seed) {
    const Scene scene(GroundParams{}, pads, seed);
    CameraState st = MakeCameraState(seed, 3);
    Frame a, b;
    RenderFrame(cam, scene, {0.5, 0.5, 7}, YawPitchRoll(0.2, 0.05, -0.03), &st, &a);
    RenderFrame(cam, scene, {0.5, 0.5, 7}, YawPitchRoll(0.2, 0.05, -0.03), &st, &b);
    EXPECT_NE(a.pixels, b.pixels);  // noise and exposure move from frame to frame
    a.pixels.insert(a.pixels.end(), b.pixels.begin(), b.pixels.end());
    return a.pixels;
  };
  EXPECT_EQ(render(7), render(7));
  EXPECT_NE(render(7), render(8));
}

double MeanGrey(const Frame& f) {
  double s = 0;
  for (auto p : f.pixels) s += p;
  return s / f.pixels.size();
}

TEST(Renderer, ShadowDarkensThePadBelow) {
  const std::vector<fiducial::PadSpec> pads = {OneMarkerPad(0, 0, 0)};
  const Scene scene(GroundParams{}, pads, 1);
  CameraParams cam = CleanCamera();
  cam.sun_elevation_deg = 90.0;  // shadow straight below
  CameraState st = MakeCameraState(1, 0);
  Frame lit, shaded;
  RenderFrame(cam, scene, {0.0, 0.0, 1.5}, Quat::Identity(), &st, &lit);
  cam.shadow = true;
  RenderFrame(cam, scene, {0.0, 0.0, 1.5}, Quat::Identity(), &st, &shaded);
  const int c = 240 * 640 + 320;  // centre: a tag cell
  EXPECT_NEAR(shaded.pixels[c], std::lround(lit.pixels[c] * 0.45), 1.0);
  EXPECT_EQ(shaded.pixels[0], lit.pixels[0]);  // corner: outside the 0.35 m disc
}

TEST(Renderer, ExposureWandersWithinItsBound) {
  const Scene scene(GroundParams{}, {}, 1);
  CameraParams cam = CleanCamera();
  cam.exposure_step = 0.1;
  cam.exposure_max_log = 0.3;
  CameraState st = MakeCameraState(1, 0);
  Frame f;
  double lo = 1e9, hi = 0;
  for (int i = 0; i < 30; ++i) {
    RenderFrame(cam, scene, {0, 0, 10}, Quat::Identity(), &st, &f);
    EXPECT_LE(std::abs(st.log_exposure), 0.3);
    lo = std::min(lo, MeanGrey(f)), hi = std::max(hi, MeanGrey(f));
  }
  EXPECT_GT(hi / lo, 1.2);  // it does change
}

TEST(Scene, RejectsDuplicateTagAndEmptyPad) {
  std::vector<fiducial::PadSpec> pads = {fiducial::TwoMarkerPad(0, {0, 0, 0}),
                                         fiducial::TwoMarkerPad(0, {5, 0, 0})};
  EXPECT_THROW(Scene(GroundParams{}, pads, 1), std::invalid_argument);
  pads = {fiducial::PadSpec{}};
  try {
    Scene(GroundParams{}, pads, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "pads[0].markers: empty; allowed >= 1 marker");
  }
}

}  // namespace
}  // namespace swarmsim::camera
