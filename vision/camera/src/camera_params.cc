// The declaration of engine.camera, validation and derived quantities.
#include "swarmsim/camera/camera_params.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmsim/core/angles.h"

namespace swarmsim::camera {

const EnumTable<CameraTrigger>& CameraTriggerNames() {
  static const EnumTable<CameraTrigger> table{{CameraTrigger::kOnRequest, "on_request"},
                                              {CameraTrigger::kAlways, "always"}};
  return table;
}

const params::Table<CameraSection>& CameraTable() {
  using S = CameraSection;
  using P = CameraParams;
  // Keys of the camera itself, flat in the section.
  const auto cam = params::Inside(&S::camera);
  static const auto table =
      params::Table<S>()
          .Flag("enabled", &S::enabled,
                "every UAV carries the downward camera; the engine publishes camera_frame_t")
          .Choice("trigger", &S::trigger, CameraTriggerNames(),
                  "on_request: frames only while the UAV's module has switched the camera on (the "
                  "landing module does in its vision stage); always: every UAV in the air from "
                  "start_s on")
          .Duration("start_s", &S::start_ns, params::TimeUnit::kSeconds, 0.0, 1e7,
                    "no frames before this time [s]")
          .Integer("width_px", cam(&P::width_px), 16, 4096, "image width [pixels]")
          .Integer("height_px", cam(&P::height_px), 16, 4096, "image height [pixels]")
          .Number("hfov_deg", cam(&P::hfov_deg), 5.0, 120.0,
                  "horizontal field of view [deg] (square pixels)")
          .Number("rate_hz", cam(&P::rate_hz), 0.1, 100.0, "frame rate [Hz]")
          .Point("mount_m", cam(&P::mount_m), "camera centre in the body frame, FLU [m]")
          .Number("noise_sigma_grey", cam(&P::noise_sigma_grey), 0.0, 50.0,
                  "additive Gaussian read noise [grey levels of 255]")
          .Number("blur_sigma_px", cam(&P::blur_sigma_px), 0.0, 10.0,
                  "Gaussian blur of optics and motion [pixels]")
          .Number("exposure_step", cam(&P::exposure_step), 0.0, 1.0,
                  "per-frame step of the log exposure gain random walk")
          .Number("exposure_max_log", cam(&P::exposure_max_log), 0.0, 2.0,
                  "bound of |log exposure gain|")
          .Flag("shadow", cam(&P::shadow), "draw the UAV's shadow on the ground and pads")
          .Number("shadow_radius_m", cam(&P::shadow_radius_m), 0.0, 10.0,
                  "radius of the shadow disc [m]")
          .Number("shadow_factor", cam(&P::shadow_factor), 0.0, 1.0,
                  "brightness multiplier inside the shadow")
          .Number("sun_elevation_deg", cam(&P::sun_elevation_deg), 1.0, 90.0,
                  "sun elevation above the horizon [deg]")
          .Number("sun_azimuth_deg", cam(&P::sun_azimuth_deg), -360.0, 360.0,
                  "sun direction on the ground, CCW from east [deg]");
  return table;
}

void ValidateCameraParams(const CameraParams& params) {
  CameraSection section;
  section.camera = params;
  std::vector<std::string> errors = CameraTable().Check(section, "camera");
  if (params.max_supersample < 1 || params.max_supersample > 8) {
    errors.push_back("camera.max_supersample: " + std::to_string(params.max_supersample) +
                     " is out of range [1, 8]");
  }
  if (errors.empty()) return;
  std::string text;
  for (const std::string& e : errors) text += (text.empty() ? "" : "; ") + e;
  throw std::invalid_argument(text);
}

TimeNs FramePeriodNs(const CameraParams& params) { return SecondsToNs(1.0 / params.rate_hz); }

double TanHalfShortFov(const CameraParams& params) {
  const double short_side_px = std::min(params.width_px, params.height_px);
  return short_side_px / params.width_px * std::tan(DegToRad(params.hfov_deg) / 2.0);
}

}  // namespace swarmsim::camera
