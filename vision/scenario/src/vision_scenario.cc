#include "swarmsim/vision/vision_scenario.h"

#include "swarmsim/world/world_params.h"

namespace swarmsim::vision {

// Keys and defaults mirror camera::CameraParams (vision/camera, docs/landing.md).
std::shared_ptr<const params::Schema> CameraSectionSchema() {
  auto s = std::make_shared<params::Schema>();
  s->Bool("enabled", false,
          "every UAV carries the downward camera; the engine publishes camera_frame_t")
      .Enum(
          "trigger", "on_request", {"on_request", "always"},
          "on_request: frames only while the UAV's module has switched the camera on (the landing "
          "module does in its vision stage); always: every UAV in the air from start_s on")
      .Double("start_s", 0.0, 0.0, 1e7, "no frames before this time [s]")
      .Int("width_px", 640, 16, 4096, "image width [pixels]")
      .Int("height_px", 480, 16, 4096, "image height [pixels]")
      .Double("hfov_deg", 45.0, 5.0, 120.0, "horizontal field of view [deg] (square pixels)")
      .Double("rate_hz", 15.0, 0.1, 100.0, "frame rate [Hz]")
      .Vec3("mount_m", std::array<double, 3>{0, 0, 0}, "camera centre in the body frame, FLU [m]")
      .Double("noise_sigma_grey", 2.0, 0.0, 50.0,
              "additive Gaussian read noise [grey levels of 255]")
      .Double("blur_sigma_px", 0.6, 0.0, 10.0, "Gaussian blur of optics and motion [pixels]")
      .Double("exposure_step", 0.03, 0.0, 1.0,
              "per-frame step of the log exposure gain random walk")
      .Double("exposure_max_log", 0.3, 0.0, 2.0, "bound of |log exposure gain|")
      .Bool("shadow", false, "draw the UAV's shadow on the ground and pads")
      .Double("shadow_radius_m", 0.35, 0.0, 10.0, "radius of the shadow disc [m]")
      .Double("shadow_factor", 0.45, 0.0, 1.0, "brightness multiplier inside the shadow")
      .Double("sun_elevation_deg", 60.0, 1.0, 90.0, "sun elevation above the horizon [deg]")
      .Double("sun_azimuth_deg", 135.0, -360.0, 360.0,
              "sun direction on the ground, CCW from east [deg]");
  return s;
}

std::vector<fiducial::PadSpec> PadsFromScenario(const scenario::Scenario& scenario) {
  return fiducial::PadsOf(world::WorldTable().Bind(scenario.resolved["world"]).pads);
}

camera::CameraParams CameraParamsFromScenario(const scenario::Scenario& scenario) {
  const YAML::Node c = scenario.resolved["engine"]["camera"];
  camera::CameraParams p;
  p.width_px = c["width_px"].as<int>();
  p.height_px = c["height_px"].as<int>();
  p.hfov_deg = c["hfov_deg"].as<double>();
  p.rate_hz = c["rate_hz"].as<double>();
  p.mount_m = Vec3(c["mount_m"][0].as<double>(), c["mount_m"][1].as<double>(),
                   c["mount_m"][2].as<double>());
  p.noise_sigma_grey = c["noise_sigma_grey"].as<double>();
  p.blur_sigma_px = c["blur_sigma_px"].as<double>();
  p.exposure_step = c["exposure_step"].as<double>();
  p.exposure_max_log = c["exposure_max_log"].as<double>();
  p.shadow = c["shadow"].as<bool>();
  p.shadow_radius_m = c["shadow_radius_m"].as<double>();
  p.shadow_factor = c["shadow_factor"].as<double>();
  p.sun_elevation_deg = c["sun_elevation_deg"].as<double>();
  p.sun_azimuth_deg = c["sun_azimuth_deg"].as<double>();
  camera::ValidateCameraParams(p);
  return p;
}

}  // namespace swarmsim::vision
