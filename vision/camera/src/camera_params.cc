// Camera parameter validation and derived quantities.
#include "swarmsim/camera/camera_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "swarmsim/core/angles.h"

namespace swarmsim::camera {
namespace {

template <typename T>
void Require(bool ok, const char* field, T value, const char* allowed) {
  if (ok) return;
  std::ostringstream msg;
  msg << "camera." << field << ": " << value << "; allowed " << allowed;
  throw std::invalid_argument(msg.str());
}

}  // namespace

void ValidateCameraParams(const CameraParams& p) {
  Require(p.width_px >= 16 && p.width_px <= 8192, "width_px", p.width_px, "16..8192");
  Require(p.height_px >= 16 && p.height_px <= 8192, "height_px", p.height_px, "16..8192");
  Require(p.hfov_deg > 1.0 && p.hfov_deg < 150.0, "hfov_deg", p.hfov_deg, "(1, 150)");
  Require(p.rate_hz > 0.0 && p.rate_hz <= 1000.0, "rate_hz", p.rate_hz, "(0, 1000]");
  Require(p.noise_sigma_grey >= 0.0, "noise_sigma_grey", p.noise_sigma_grey, ">= 0");
  Require(p.blur_sigma_px >= 0.0 && p.blur_sigma_px <= 20.0, "blur_sigma_px", p.blur_sigma_px,
          "[0, 20]");
  Require(p.exposure_step >= 0.0, "exposure_step", p.exposure_step, ">= 0");
  Require(p.exposure_max_log >= 0.0 && p.exposure_max_log <= 2.0, "exposure_max_log",
          p.exposure_max_log, "[0, 2]");
  Require(p.shadow_radius_m > 0.0, "shadow_radius_m", p.shadow_radius_m, "> 0");
  Require(p.shadow_factor >= 0.0 && p.shadow_factor <= 1.0, "shadow_factor", p.shadow_factor,
          "[0, 1]");
  Require(p.sun_elevation_deg > 5.0 && p.sun_elevation_deg <= 90.0, "sun_elevation_deg",
          p.sun_elevation_deg, "(5, 90]");
  Require(p.max_supersample >= 1 && p.max_supersample <= 8, "max_supersample", p.max_supersample,
          "1..8");
}

fiducial::Intrinsics MakeIntrinsics(const CameraParams& p) {
  fiducial::Intrinsics k;
  k.width_px = p.width_px;
  k.height_px = p.height_px;
  k.fx = (p.width_px / 2.0) / std::tan(DegToRad(p.hfov_deg) / 2.0);
  k.fy = k.fx;
  k.cx = (p.width_px - 1) / 2.0;
  k.cy = (p.height_px - 1) / 2.0;
  return k;
}

TimeNs FramePeriodNs(const CameraParams& p) { return SecondsToNs(1.0 / p.rate_hz); }

}  // namespace swarmsim::camera
