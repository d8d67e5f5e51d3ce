// RenderFrame: ray-cast ground texture, perspective-warped pad quads,
// shadow, exposure, blur, noise.
#include "swarmsim/camera/renderer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "swarmsim/camera/camera_model.h"

namespace swarmsim::camera {
namespace {

constexpr float kSkyReflectance = 0.85f;        // rays that miss the ground
constexpr double kSupersampleBudgetPx = 2.5e5;  // max supersampled pixels per quad

// World ray direction of pixel (u, v) for the camera (not normalised; its
// camera-z component is 1): d = R * ((u - cx)/fx, (v - cy)/fy, 1).
struct RayBasis {
  double du[3];  // d(d)/du
  double dv[3];  // d(d)/dv
  double d0[3];  // d at pixel (0, 0)
};

RayBasis MakeRayBasis(const CameraPose& pose, const fiducial::Intrinsics& k) {
  const Mat3& r = pose.world_from_camera;
  RayBasis b;
  for (int i = 0; i < 3; ++i) {
    b.du[i] = r[i * 3] / k.fx;
    b.dv[i] = r[i * 3 + 1] / k.fy;
    b.d0[i] = r[i * 3 + 2] - r[i * 3] * k.cx / k.fx - r[i * 3 + 1] * k.cy / k.fy;
  }
  return b;
}

// Ground point hit by the ray of pixel (u, v); false if the ray misses the ground.
inline bool GroundHit(const RayBasis& b, const Vec3& c, double h, double u, double v, double* x,
                      double* y) {
  const double dz = b.d0[2] + b.du[2] * u + b.dv[2] * v;
  if (!(dz < -1e-12) || c.z() <= h) return false;
  const double t = (h - c.z()) / dz;
  *x = c.x() + t * (b.d0[0] + b.du[0] * u + b.dv[0] * v);
  *y = c.y() + t * (b.d0[1] + b.du[1] * u + b.dv[1] * v);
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
  const double axis_z = pose.world_from_camera[8];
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
      double x = 0, y = 0;
      const double u = (j + 0.5) * kGridPx - 0.5, v = (i + 0.5) * kGridPx - 0.5;
      grid.at<float>(i, j) = GroundHit(b, c, h, u, v, &x, &y)
                                 ? scene.GroundReflectance(x, y, coarse, /*clamp=*/false)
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
    double d[3];
    for (int i = 0; i < 3; ++i) d[i] = b.d0[i] + b.dv[i] * v;
    for (int u = 0; u < img->cols; ++u) {
      float value = base[u];
      if (any_fine && d[2] < -1e-12 && c.z() > h) {
        const double t = (h - c.z()) / d[2];
        value += scene.GroundDetail(c.x() + t * d[0], c.y() + t * d[1], fine);
      }
      row[u] = std::clamp(value, 0.02f, 0.98f);
      for (int i = 0; i < 3; ++i) d[i] += b.du[i];
    }
  }
}

// Homography ground (X, Y, 1) at height z -> pixel (u, v, 1).
cv::Matx33d GroundToImage(const CameraPose& pose, const fiducial::Intrinsics& k, double z) {
  const Mat3& r = pose.world_from_camera;  // camera -> world; rows of R^T are its columns
  const cv::Matx33d rt(r[0], r[3], r[6], r[1], r[4], r[7], r[2], r[5], r[8]);
  const cv::Vec3d t =
      rt * cv::Vec3d(-pose.position_m.x(), -pose.position_m.y(), z - pose.position_m.z());
  const cv::Matx33d ext(rt(0, 0), rt(0, 1), t[0], rt(1, 0), rt(1, 1), t[1], rt(2, 0), rt(2, 1),
                        t[2]);
  const cv::Matx33d kk(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  return kk * ext;
}

// Draws one quad: nearest-neighbour warp of its cell bitmap into a
// supersampled copy of its bounding box, area-averaged back (anti-aliasing).
void DrawQuad(const SceneQuad& q, const CameraPose& pose, const fiducial::Intrinsics& k,
              int max_supersample, cv::Mat* img) {
  const double c = std::cos(q.yaw_rad), s = std::sin(q.yaw_rad);
  double lo_u = 1e300, hi_u = -1e300, lo_v = 1e300, hi_v = -1e300;
  bool all_in_front = true;
  for (int i = 0; i < 4; ++i) {
    const double lx = (i == 0 || i == 3) ? -q.half_width_x_m : q.half_width_x_m;
    const double ly = (i < 2) ? -q.half_width_y_m : q.half_width_y_m;
    const Vec3 corner{q.center_x_m + c * lx - s * ly, q.center_y_m + s * lx + c * ly, q.z_m};
    double u = 0.0, v = 0.0;
    if (!ProjectWorldPoint(pose, k, corner, &u, &v)) {
      all_in_front = false;
      break;
    }
    lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u);
    lo_v = std::min(lo_v, v), hi_v = std::max(hi_v, v);
  }
  int x0 = 0, y0 = 0, x1 = img->cols, y1 = img->rows;  // ROI [x0, x1) x [y0, y1)
  if (all_in_front) {
    x0 = std::max(0, static_cast<int>(std::floor(lo_u)) - 1);
    y0 = std::max(0, static_cast<int>(std::floor(lo_v)) - 1);
    x1 = std::min(img->cols, static_cast<int>(std::ceil(hi_u)) + 2);
    y1 = std::min(img->rows, static_cast<int>(std::ceil(hi_v)) + 2);
  }
  if (x1 <= x0 || y1 <= y0) return;
  const int w = x1 - x0, h = y1 - y0;
  const int ss = std::clamp(static_cast<int>(std::sqrt(kSupersampleBudgetPx / (double(w) * h))), 1,
                            max_supersample);
  // dst (xs, ys) in the supersampled ROI -> image pixel (u, v).
  const double o = 0.5 / ss - 0.5;
  const cv::Matx33d from_ss(1.0 / ss, 0, o + x0, 0, 1.0 / ss, o + y0, 0, 0, 1);
  // ground (X, Y) -> bitmap pixel (column, row), pixel centres at integers.
  const int n = q.bitmap_cells;
  const double sx = n / (2.0 * q.half_width_x_m), sy = n / (2.0 * q.half_width_y_m);
  const double ex = -(c * q.center_x_m + s * q.center_y_m);
  const double ey = -(-s * q.center_x_m + c * q.center_y_m);
  const cv::Matx33d to_tex(sx * c, sx * s, sx * (ex + q.half_width_x_m) - 0.5,   //
                           sy * s, -sy * c, sy * (q.half_width_y_m - ey) - 0.5,  //
                           0, 0, 1);
  const cv::Matx33d map = to_tex * GroundToImage(pose, k, q.z_m).inv() * from_ss;
  // Channel 0: reflectance, channel 1: coverage (1 inside the quad, 0 outside).
  cv::Mat src(n, n, CV_32FC2);
  for (int i = 0; i < n * n; ++i) src.at<cv::Vec2f>(i / n, i % n) = {q.bitmap[i], 1.0f};
  cv::Mat warped;
  cv::warpPerspective(src, warped, cv::Mat(map), cv::Size(w * ss, h * ss),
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
  const double el = params.sun_elevation_deg * std::numbers::pi / 180.0;
  const double az = params.sun_azimuth_deg * std::numbers::pi / 180.0;
  const double run = (body_m.z() - h) / std::tan(el);  // horizontal shift of the shadow, m
  const double sx = body_m.x() - run * std::cos(az), sy = body_m.y() - run * std::sin(az);
  const double r = params.shadow_radius_m;
  const RayBasis b = MakeRayBasis(pose, k);
  const auto factor = static_cast<float>(params.shadow_factor);
  for (int v = 0; v < img->rows; ++v) {
    float* row = img->ptr<float>(v);
    for (int u = 0; u < img->cols; ++u) {
      double x = 0, y = 0;
      if (!GroundHit(b, pose.position_m, h, u, v, &x, &y)) continue;
      if ((x - sx) * (x - sx) + (y - sy) * (y - sy) < r * r) row[u] *= factor;
    }
  }
}

}  // namespace

CameraState MakeCameraState(std::uint64_t scenario_seed, std::uint32_t uav) {
  CameraState st;
  st.rng = engine::Rng(engine::StreamSeed(scenario_seed, engine::StreamId::kCamera, uav));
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
