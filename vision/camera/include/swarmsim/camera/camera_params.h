// Parameters of the simulated downward camera and of the ground it sees
// (the model half of the camera's model/data split). Defaults: docs/landing.md.
#pragma once

#include "swarmsim/core/time.h"
#include "swarmsim/core/vec.h"
#include "swarmsim/fiducial/intrinsics.h"

namespace swarmsim::camera {

// A pinhole camera fixed to the body, looking down (mounting.h).
struct CameraParams {
  int width_px = 640;             // image width, pixels
  int height_px = 480;            // image height, pixels
  double hfov_deg = 45.0;         // horizontal field of view, degrees (square pixels)
  double rate_hz = 15.0;          // frame rate, Hz
  Vec3 mount_m = Vec3::Zero();    // camera centre in the body frame (FLU), m
  double noise_sigma_grey = 2.0;  // additive Gaussian read noise, grey levels (of 255); 0 = none
  double blur_sigma_px = 0.6;     // Gaussian blur of optics and motion, pixels; 0 = none
  double exposure_step = 0.03;    // per-frame step of the log exposure gain random walk; 0 = fixed
  double exposure_max_log = 0.3;  // bound of |log gain| (0.3: gain 0.74 .. 1.35)
  bool shadow = false;            // draw the UAV's shadow on the ground and pads
  double shadow_radius_m = 0.35;  // radius of the shadow disc, m
  double shadow_factor = 0.45;    // brightness multiplier inside the shadow
  double sun_elevation_deg = 60.0;  // sun elevation above the horizon, degrees
  double sun_azimuth_deg = 135.0;   // sun direction on the ground, from +x (east) CCW, degrees
  int max_supersample = 4;          // anti-aliasing: up to this many samples per pixel side
};

// The flat ground the camera sees.
struct GroundParams {
  double height_m = 0.0;      // ground height (ENU z), m
  double mean_grey = 0.40;    // mean reflectance of the ground, 0..1
  double contrast = 0.18;     // amplitude of the grass-like noise texture, 0..1
  double paper_white = 0.92;  // reflectance of pad board and white tag cells, 0..1
  double ink_black = 0.06;    // reflectance of black tag cells, 0..1
};

// Checks every field; throws std::invalid_argument("camera.<field>: <value>; allowed <range>").
void ValidateCameraParams(const CameraParams& params);

// Intrinsics of `params`: fx = fy = (width/2) / tan(hfov/2), principal point at
// the image centre ((width-1)/2, (height-1)/2).
fiducial::Intrinsics MakeIntrinsics(const CameraParams& params);

// Frame period, ns (rounded to the nearest ns); frames are taken at k * period.
TimeNs FramePeriodNs(const CameraParams& params);

}  // namespace swarmsim::camera
