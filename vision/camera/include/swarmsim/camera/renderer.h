// Renders one camera frame: ground, pads, the UAV's shadow, exposure, blur
// and sensor noise. RenderFrame(params, scene, pose, state, frame) reads the
// model (params, scene) and advances the per-UAV data (state).
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/camera/camera_params.h"
#include "swarmsim/camera/scene.h"
#include "swarmsim/core/random.h"
#include "swarmsim/core/vec.h"
#include "swarmsim/fiducial/intrinsics.h"

namespace swarmsim::camera {

// Per-UAV mutable camera state.
struct CameraState {
  RandomStream rng;           // exposure and read-noise stream
  double log_exposure = 0.0;  // current log exposure gain
  std::int64_t frames = 0;    // frames rendered so far
};

// State of UAV `uav`'s camera: stream (seed, kVision, VisionPurpose::kCameraNoise,
// uav) (streams.h).
CameraState MakeCameraState(std::uint64_t scenario_seed, std::uint32_t uav);

// One 8-bit grey image with its intrinsics (the content of camera_frame_t).
struct Frame {
  fiducial::Intrinsics intrinsics;   // pinhole intrinsics
  std::vector<std::uint8_t> pixels;  // width * height, row-major, 0 = black
};

// Renders the view of the body at `position_m` (ENU, m) with `attitude` (body
// -> ENU) into `frame` (resized as needed). `params` must be valid
// (ValidateCameraParams). Pixels whose ray misses the ground show a uniform sky.
void RenderFrame(const CameraParams& params, const Scene& scene, const Vec3& position_m,
                 const Quat& attitude, CameraState* state, Frame* frame);

}  // namespace swarmsim::camera
