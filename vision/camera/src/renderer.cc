// RenderFrame: ray-cast ground texture, perspective-warped pad quads,
// shadow, exposure, blur, noise.
#include "swarmsim/camera/renderer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "swarmsim/camera/camera_model.h"
#include "swarmsim/camera/streams.h"
#include "swarmsim/core/angles.h"

namespace swarmsim::camera {
namespace {

constexpr float kSkyReflectance = 0.85f;        // rays that miss the ground
constexpr double kSupersampleBudgetPx = 2.5e5;  // max supersampled pixels per quad

// World ray direction of pixel (u, v) for the camera (not normalised; its
// camera-z component is 1): d = R * ((u - cx)/fx, (v - cy)/fy, 1) = d0 + u du + v dv.
struct RayBasis {
  Vec3 du;  // d(d)/du
  Vec3 dv;  // d(d)/dv
  Vec3 d0;  // d at pixel (0, 0)
};

RayBasis MakeRayBasis(const CameraPose& pose, const fiducial::Intrinsics& k) {
  const Mat3& r = pose.world_from_camera;
  return {r.col(0) / k.fx, r.col(1) / k.fy,
          r.col(2) - r.col(0) * k.cx / k.fx - r.col(1) * k.cy / k.fy};
}

// Ground point (x, y) hit by the ray of pixel (u, v) from camera centre `c` on the
// plane z = h; false if the ray misses the ground.
inline bool GroundHit(const RayBasis& b, const Vec3& c, double h, double u, double v, Vec2* xy) {
  const Vec3 d = b.d0 + b.du * u + b.dv * v;
  if (!(d.z() < -1e-12) || c.z() <= h) return false;
  *xy = c.head<2>() + (h - c.z()) / d.z() * d.head<2>();
  return true;
}

// Ground colour of every pixel. Texture octaves whose lattice spacing is at
// least kCoarseSpacingPx are smooth at pixel scale: they are evaluated on a
// grid every kGridPx pixels and bilinearly interpolated; finer ones per pixel.
void RenderGround(const Scene& scene, const CameraPose& pose, const fiducial::Intrinsics& k,
                  cv::Mat* img) {
  constexpr int kGridPx = 8;
  constexpr double kCoarseSpacingPx = 48.0;
  const double h = scene.Ground().height_m;
  const Vec3& c = pose.position_m;
  const RayBasis b = MakeRayBasis(pose, k);
  // Pixel footprint on the ground at the image centre (distance along the
  // optical axis / f); the texture keeps octaves coarser than ~2 of them.
  const double axis_z = pose.world_from_camera(2, 2);
  const double depth = axis_z < -1e-6 ? (h - c.z()) / axis_z : std::max(c.z() - h, 0.01);
  const double footprint = std::max(depth, 0.01) / k.fx;
  float weights[Scene::kOctaves];
  scene.OctaveWeights(footprint, weights);
  float coarse[Scene::kOctaves] = {}, fine[Scene::kOctaves] = {};
  for (int o = 0; o < Scene::kOctaves; ++o) {
    (Scene::OctaveSpacingM(o) / footprint >= kCoarseSpacingPx ? coarse : fine)[o] = weights[o];
  }
  // Coarse part (mean grey included) on the grid, upsampled to the image.
  const int gw = (img->cols + kGridPx - 1) / kGridPx, gh = (img->rows + kGridPx - 1) / kGridPx;
  cv::Mat grid(gh, gw, CV_32F);
  for (int i = 0; i < gh; ++i) {
    for (int j = 0; j < gw; ++j) {
      Vec2 xy;
      const double u = (j + 0.5) * kGridPx - 0.5, v = (i + 0.5) * kGridPx - 0.5;
      grid.at<float>(i, j) = GroundHit(b, c, h, u, v, &xy)
                                 ? scene.GroundReflectance(xy.x(), xy.y(), coarse, /*clamp=*/false)
                                 : kSkyReflectance;
    }
  }
  cv::Mat up;
  cv::resize(grid, up, cv::Size(gw * kGridPx, gh * kGridPx), 0, 0, cv::INTER_LINEAR);
  bool any_fine = false;
  for (float w : fine) any_fine = any_fine || w != 0.0f;
  for (int v = 0; v < img->rows; ++v) {
    float* row = img->ptr<float>(v);
    const float* base = up.ptr<float>(v);
    Vec3 d = b.d0 + b.dv * v;
    for (int u = 0; u < img->cols; ++u) {
      float value = base[u];
      if (any_fine && d.z() < -1e-12 && c.z() > h) {
        const double t = (h - c.z()) / d.z();
        value += scene.GroundDetail(c.x() + t * d.x(), c.y() + t * d.y(), fine);
      }
      row[u] = std::clamp(value, 0.02f, 0.98f);
      d += b.du;
    }
  }
}

// Homography ground (X, Y, 1) at height z -> pixel (u, v, 1): K [r1 r2 t] of the
// camera-from-world transform.
Mat3 GroundToImage(const CameraPose& pose, const fiducial::Intrinsics& k, double z) {
  const Mat3 camera_from_world = pose.world_from_camera.transpose();
  Mat3 extrinsic;
  extrinsic << camera_from_world.col(0), camera_from_world.col(1),
      camera_from_world * (Vec3(0.0, 0.0, z) - pose.position_m);
  Mat3 intrinsic;
  intrinsic << k.fx, 0, k.cx,  //
      0, k.fy, k.cy,           //
      0, 0, 1;
  return intrinsic * extrinsic;
}

// `m` as an OpenCV matrix (row-major).
cv::Matx33d ToCv(const Mat3& m) {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
}

// Draws one quad: nearest-neighbour warp of its cell bitmap into a
// supersampled copy of its bounding box, area-averaged back (anti-aliasing).
void DrawQuad(const SceneQuad& q, const CameraPose& pose, const fiducial::Intrinsics& k,
              int max_supersample, cv::Mat* img) {
  const Eigen::Rotation2Dd world_from_quad(q.yaw_rad);
  Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);  // image bounds, pixels
  bool all_in_front = true;
  for (int i = 0; i < 4; ++i) {
    const Vec2 corner_quad((i == 0 || i == 3) ? -q.half_size_m.x() : q.half_size_m.x(),
                           i < 2 ? -q.half_size_m.y() : q.half_size_m.y());
    Vec3 corner;
    corner << q.center_m.head<2>() + world_from_quad * corner_quad, q.center_m.z();
    const std::optional<Vec2> uv = ProjectWorldPoint(pose, k, corner);
    if (!uv) {
      all_in_front = false;
      break;
    }
    lo = lo.cwiseMin(*uv);
    hi = hi.cwiseMax(*uv);
  }
  int x0 = 0, y0 = 0, x1 = img->cols, y1 = img->rows;  // ROI [x0, x1) x [y0, y1)
  if (all_in_front) {
    x0 = std::max(0, static_cast<int>(std::floor(lo.x())) - 1);
    y0 = std::max(0, static_cast<int>(std::floor(lo.y())) - 1);
    x1 = std::min(img->cols, static_cast<int>(std::ceil(hi.x())) + 2);
    y1 = std::min(img->rows, static_cast<int>(std::ceil(hi.y())) + 2);
  }
  if (x1 <= x0 || y1 <= y0) return;
  const int w = x1 - x0, h = y1 - y0;
  const int ss = std::clamp(static_cast<int>(std::sqrt(kSupersampleBudgetPx / (double(w) * h))), 1,
                            max_supersample);
  // dst (xs, ys) in the supersampled ROI -> image pixel (u, v).
  const double o = 0.5 / ss - 0.5;
  Mat3 image_from_ss;
  image_from_ss << 1.0 / ss, 0, o + x0,  //
      0, 1.0 / ss, o + y0,               //
      0, 0, 1;
  // ground (X, Y) -> quad frame -> bitmap pixel (column, row), pixel centres at integers.
  const Eigen::Matrix2d quad_from_world = world_from_quad.toRotationMatrix().transpose();
  Mat3 quad_from_ground = Mat3::Identity();
  quad_from_ground.topLeftCorner<2, 2>() = quad_from_world;
  quad_from_ground.topRightCorner<2, 1>() = -quad_from_world * q.center_m.head<2>();
  const int n = q.bitmap_cells;
  const double sx = n / (2.0 * q.half_size_m.x()), sy = n / (2.0 * q.half_size_m.y());
  Mat3 cell_from_quad;
  cell_from_quad << sx, 0, sx * q.half_size_m.x() - 0.5,  //
      0, -sy, sy * q.half_size_m.y() - 0.5,               //
      0, 0, 1;
  const Mat3 map = cell_from_quad * quad_from_ground *
                   GroundToImage(pose, k, q.center_m.z()).inverse() * image_from_ss;
  // Channel 0: reflectance, channel 1: coverage (1 inside the quad, 0 outside).
  cv::Mat src(n, n, CV_32FC2);
  for (int i = 0; i < n * n; ++i) src.at<cv::Vec2f>(i / n, i % n) = {q.bitmap[i], 1.0f};
  cv::Mat warped;
  cv::warpPerspective(src, warped, cv::Mat(ToCv(map)), cv::Size(w * ss, h * ss),
                      cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                      cv::Scalar(0, 0));
  if (ss > 1) cv::resize(warped, warped, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  cv::Mat roi = (*img)(cv::Rect(x0, y0, w, h));
  for (int r = 0; r < h; ++r) {
    float* p = roi.ptr<float>(r);
    const cv::Vec2f* vm = warped.ptr<cv::Vec2f>(r);
    for (int col = 0; col < w; ++col) p[col] = p[col] * (1.0f - vm[col][1]) + vm[col][0];
  }
}

// Darkens the disc of the UAV's shadow on the ground plane.
void DrawShadow(const CameraParams& params, const Scene& scene, const Vec3& body_m,
                const CameraPose& pose, const fiducial::Intrinsics& k, cv::Mat* img) {
  const double h = scene.Ground().height_m;
  if (body_m.z() <= h) return;
  const double elevation = DegToRad(params.sun_elevation_deg);
  const double azimuth = DegToRad(params.sun_azimuth_deg);
  const double run = (body_m.z() - h) / std::tan(elevation);  // horizontal shift of the shadow, m
  const Vec2 centre = body_m.head<2>() - run * Vec2(std::cos(azimuth), std::sin(azimuth));
  const double r2 = params.shadow_radius_m * params.shadow_radius_m;
  const RayBasis b = MakeRayBasis(pose, k);
  const auto factor = static_cast<float>(params.shadow_factor);
  for (int v = 0; v < img->rows; ++v) {
    float* row = img->ptr<float>(v);
    for (int u = 0; u < img->cols; ++u) {
      Vec2 xy;
      if (!GroundHit(b, pose.position_m, h, u, v, &xy)) continue;
      if ((xy - centre).squaredNorm() < r2) row[u] *= factor;
    }
  }
}

}  // namespace

CameraState MakeCameraState(std::uint64_t scenario_seed, std::uint32_t uav) {
  CameraState st;
  st.rng = RandomStream(scenario_seed, StreamComponent::kVision, VisionPurpose::kCameraNoise, uav);
  return st;
}

void RenderFrame(const CameraParams& params, const Scene& scene, const Vec3& position_m,
                 const Quat& attitude, CameraState* state, Frame* frame) {
  const fiducial::Intrinsics k = MakeIntrinsics(params);
  const CameraPose pose = CameraPoseOf(params, position_m, attitude);
  cv::Mat img(k.height_px, k.width_px, CV_32F);
  RenderGround(scene, pose, k, &img);
  for (const SceneQuad& q : scene.Quads()) DrawQuad(q, pose, k, params.max_supersample, &img);
  if (params.shadow) DrawShadow(params, scene, position_m, pose, k, &img);
  if (params.exposure_step > 0.0) {
    state->log_exposure =
        std::clamp(state->log_exposure + params.exposure_step * state->rng.Normal(),
                   -params.exposure_max_log, params.exposure_max_log);
  }
  if (params.blur_sigma_px > 0.0) {
    cv::GaussianBlur(img, img, cv::Size(0, 0), params.blur_sigma_px, params.blur_sigma_px,
                     cv::BORDER_REFLECT);
  }
  const float scale = static_cast<float>(255.0 * std::exp(state->log_exposure));
  frame->intrinsics = k;
  frame->pixels.resize(static_cast<std::size_t>(k.width_px) * k.height_px);
  std::uint8_t* out = frame->pixels.data();
  const double sigma = params.noise_sigma_grey;
  const auto noise_scale = static_cast<float>(sigma * std::sqrt(3.0));
  for (int v = 0; v < img.rows; ++v) {
    const float* row = img.ptr<float>(v);
    for (int u = 0; u < img.cols; ++u) {
      float g = row[u] * scale;
      if (sigma > 0.0) {
        // Irwin-Hall: four 16-bit uniforms from one draw, sum - 2 has variance 1/3.
        const std::uint64_t r = state->rng.NextU64();
        const float sum = static_cast<float>((r & 0xffff) + ((r >> 16) & 0xffff) +
                                             ((r >> 32) & 0xffff) + (r >> 48)) *
                          (1.0f / 65536.0f);
        g += noise_scale * (sum - 2.0f);
      }
      *out++ = static_cast<std::uint8_t>(std::clamp(static_cast<int>(std::lround(g)), 0, 255));
    }
  }
  ++state->frames;
}

}  // namespace swarmsim::camera
