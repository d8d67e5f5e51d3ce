// Parameters of the simulated downward camera and of the ground it sees (the
// model half of the camera's model/data split), and their declaration: the
// scenario's `engine.camera` section is CameraTable(), bound to CameraSection.
// Light: core only (the scenario schema links it). Defaults: docs/landing.md.
#pragma once

#include <cstdint>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/params.h"
#include "swarmsim/core/time.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::camera {

/// A pinhole camera fixed to the body, looking down (mounting.h).
struct CameraParams {
  int width_px = 640;             ///< image width [pixels]
  int height_px = 480;            ///< image height [pixels]
  double hfov_deg = 45.0;         ///< horizontal field of view [deg] (square pixels)
  double rate_hz = 15.0;          ///< frame rate [Hz]
  Vec3 mount_m = Vec3::Zero();    ///< camera centre in the body frame (FLU) [m]
  double noise_sigma_grey = 2.0;  ///< additive read noise [grey levels of 255]; 0 = none
  double blur_sigma_px = 0.6;     ///< Gaussian blur of optics and motion [pixels]; 0 = none
  double exposure_step = 0.03;  ///< per-frame step of the log exposure gain random walk; 0 = fixed
  double exposure_max_log = 0.3;    ///< bound of |log gain| (0.3: gain 0.74 .. 1.35)
  bool shadow = false;              ///< draw the UAV's shadow on the ground and pads
  double shadow_radius_m = 0.35;    ///< radius of the shadow disc [m]
  double shadow_factor = 0.45;      ///< brightness multiplier inside the shadow
  double sun_elevation_deg = 60.0;  ///< sun elevation above the horizon [deg]
  double sun_azimuth_deg = 135.0;   ///< sun direction on the ground, CCW from east [deg]
  int max_supersample = 4;          ///< anti-aliasing: up to this many samples per pixel side
                                    ///< (1..8; not a scenario key)
};

/// The flat ground the camera sees.
struct GroundParams {
  double height_m = 0.0;      ///< ground height (ENU z) [m]
  double mean_grey = 0.40;    ///< mean reflectance of the ground, 0..1
  double contrast = 0.18;     ///< amplitude of the grass-like noise texture, 0..1
  double paper_white = 0.92;  ///< reflectance of pad board and white tag cells, 0..1
  double ink_black = 0.06;    ///< reflectance of black tag cells, 0..1
};

/// When a UAV's camera takes frames.
enum class CameraTrigger : std::uint8_t {
  kOnRequest,  ///< while its module has switched it on (camera_control_t)
  kAlways,     ///< whenever the UAV is in the air
};

/// Names of CameraTrigger: "on_request", "always".
const EnumTable<CameraTrigger>& CameraTriggerNames();

/// The scenario's `engine.camera`: whether every UAV carries the camera, when it
/// takes frames, and the camera itself.
struct CameraSection {
  bool enabled = false;                               ///< every UAV carries the camera
  CameraTrigger trigger = CameraTrigger::kOnRequest;  ///< when frames are taken
  TimeNs start_ns = 0;                                ///< no frame before this time [ns]
  CameraParams camera;                                ///< the camera
};

/// The declaration of `engine.camera` (the engine's section references its schema).
const params::Table<CameraSection>& CameraTable();

/// Checks `params` against CameraTable()'s ranges (and max_supersample against
/// 1..8); throws std::invalid_argument "camera.<key>: <value> is out of range [a, b]"
/// (one line per problem, separated by "; ").
void ValidateCameraParams(const CameraParams& params);

/// Frame period [ns] (rounded to the nearest ns); frames are taken at k * period.
TimeNs FramePeriodNs(const CameraParams& params);

/// tan(half the field of view across the image's shorter side) (square pixels):
/// the view is 2 * height * this wide on that side.
double TanHalfShortFov(const CameraParams& params);

}  // namespace swarmsim::camera
