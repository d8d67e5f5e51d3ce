// One UAV's landing as a module agent: climb (from the ground) or take over in
// the air, fly to the surveyed pad coordinates on the GNSS estimate, then land
// by the chosen strategy - the GPS-only baseline, or Algorithm 8.1 / 8.2 on the
// UAV's own camera frames (the camera is switched on for the vision stage only).
//
// Consumes (agent::Tick): its own estimate, its camera frames (camera_frame_t).
// Produces (agent::Actions): ARM, TAKEOFF, GOTO, VELOCITY and LAND commands,
// camera on/off, events `landing_start`, `landing_complete` (detail: strategy,
// pad) and, with trace_frames, `landing_frame` (frame_ns, phase, tag, seen,
// x_m, y_m, z_m: the landing point in level axes at the UAV).
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "swarmsim/agent/agent.h"
#include "swarmsim/core/time.h"
#include "swarmsim/fiducial/pad.h"
#include "swarmsim/landing/landing_agent.h"
#include "swarmsim/landing/landing_params.h"
#include "swarmsim/landing/pad_detector.h"

namespace swarmsim::landing {

/// What the agents of one landing module share (read-only): their parameters and what
/// they know of the run.
struct LandingSetup {
  LandingModuleParams params;               ///< modules[].params
  std::vector<fiducial::PadSpec> pads;      ///< surveyed pads (world.pads); pad k = entry k
  double tan_half_short_fov = 0.3107;       ///< the camera's (camera::TanHalfShortFov)
};

/// The agent of one UAV, landing on pad `pad` (an index into setup.pads).
class LandingModuleAgent : public agent::Agent {
 public:
  /// `setup` is shared by the agents of one module; `pad` indexes setup->pads.
  LandingModuleAgent(std::shared_ptr<const LandingSetup> setup, int pad);

  void Step(const agent::Tick& tick, agent::Actions& act) override;
  bool Done() const override { return stage_ == Stage::kDone; }
  /// strategy, pad, landed, landing_time_s (thesis: from the first detection of
  /// the pad, GPS: from the land command, to the disarm; null if not landed),
  /// frames, frames_without_pad, longest_gap_frames, marker_switches, aborted.
  nlohmann::json Metrics() const override;

 private:
  enum class Stage : std::uint8_t { kStart, kClimb, kApproach, kVision, kFinal, kDone };

  // Feeds one camera frame to the detector and the landing logic; sends its command.
  void OnFrame(const agent::Tick& tick, const camera_frame_t& frame, agent::Actions& act);

  std::shared_ptr<const LandingSetup> setup_;  // module parameters and pads
  const fiducial::PadSpec& pad_;               // target pad
  Stage stage_ = Stage::kStart;                // where the UAV is
  LandingParams landing_;          // Tables 8.1-8.2, handover resolved for this pad
  std::optional<LandingAgent> logic_;  // Alg. 8.1 / 8.2; none for the GPS strategy
  PadDetector detector_high_;      // this UAV's own detector, high up
  PadDetector detector_low_;       // the same with the faster low-altitude decimation
  TimeNs approach_ns_ = -1;        // go-to sent
  TimeNs land_ns_ = -1;            // final `land` sent
  TimeNs disarmed_ns_ = -1;        // disarm seen
};

}  // namespace swarmsim::landing
