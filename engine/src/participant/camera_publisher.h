// The engine's downward cameras: renders the frames of the UAVs whose camera
// is on, at k * frame period, from the true pose at that instant, and builds
// the camera_frame_t messages. One Scene (ground + pads) for every UAV; one
// CameraState (noise, exposure) per UAV.
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/camera/camera_params.h"
#include "swarmsim/camera/renderer.h"
#include "swarmsim/camera/scene.h"
#include "swarmsim/camera_frame_t.hpp"
#include "swarmsim/core/time.h"
#include "swarmsim/engine/swarm.h"

namespace swarmsim::engine {

/// Cameras of every UAV of one swarm.
class CameraPublisher {
 public:
  /// The cameras of `section` (engine.camera; its camera is validated, throws
  /// std::invalid_argument) for `uav_count` UAVs looking at `scene`; `seed` is the
  /// scenario seed of the per-UAV camera streams.
  CameraPublisher(const camera::CameraSection& section, camera::Scene scene, int uav_count,
                  std::uint64_t seed);

  /// Switches UAV `uav`'s camera on or off (on_request); ignores unknown UAVs.
  void Switch(int uav, bool on);
  /// Next frame time strictly after `t_ns` (frames are at k * period) [ns].
  TimeNs NextFrameAfter(TimeNs t_ns) const;
  /// Renders the frames due at `t_ns` (a frame time; swarm stepped to it) and
  /// appends them, by UAV id.
  void Render(const Swarm& swarm, TimeNs t_ns, std::vector<camera_frame_t>* frames);

  /// Frame period [ns].
  TimeNs PeriodNs() const { return period_ns_; }
  /// Frames rendered so far.
  std::int64_t FramesRendered() const { return frames_rendered_; }
  /// Pads of the scene.
  const std::vector<fiducial::PadSpec>& Pads() const { return scene_.Pads(); }

 private:
  camera::CameraSection section_;            // camera model, trigger, start
  camera::Scene scene_;                      // what every camera sees
  TimeNs period_ns_;                         // frame period [ns]
  std::vector<bool> on_;                     // per UAV: switched on (on_request)
  std::vector<camera::CameraState> states_;  // per UAV: noise and exposure
  camera::Frame frame_;                      // render buffer
  std::int64_t frames_rendered_ = 0;         // count
};

}  // namespace swarmsim::engine
