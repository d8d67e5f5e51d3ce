#include "swarmsim/vision/vision_scenario.h"

#include <numbers>

namespace swarmsim::vision {

std::vector<fiducial::PadSpec> PadsFromScenario(const scenario::Scenario& scenario) {
  std::vector<fiducial::PadSpec> pads;
  int next_tag = 0;
  for (const YAML::Node& p : scenario.resolved["world"]["pads"]) {
    std::vector<double> sizes = {p["big_size_m"].as<double>(), p["small_size_m"].as<double>()};
    if (p["layout"].as<std::string>() == "three_marker")
      sizes.push_back(p["tiny_size_m"].as<double>());
    const int id = static_cast<int>(pads.size());
    pads.push_back(fiducial::SideBySidePad(
        id, next_tag, p["x_m"].as<double>(), p["y_m"].as<double>(),
        p["heading_deg"].as<double>() * std::numbers::pi / 180.0, sizes, p["gap_m"].as<double>()));
    pads.back().z_m = p["z_m"].as<double>();
    next_tag += static_cast<int>(sizes.size());
  }
  return pads;
}

camera::CameraParams CameraParamsFromScenario(const scenario::Scenario& scenario) {
  const YAML::Node c = scenario.resolved["engine"]["camera"];
  camera::CameraParams p;
  p.width_px = c["width_px"].as<int>();
  p.height_px = c["height_px"].as<int>();
  p.hfov_deg = c["hfov_deg"].as<double>();
  p.rate_hz = c["rate_hz"].as<double>();
  p.mount_x_m = c["mount_m"][0].as<double>();
  p.mount_y_m = c["mount_m"][1].as<double>();
  p.mount_z_m = c["mount_m"][2].as<double>();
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
