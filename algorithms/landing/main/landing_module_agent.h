// One UAV's landing as a module agent: climb (from the ground) or take over in
// the air, fly to the surveyed pad coordinates on the GNSS estimate, then land
// by the chosen strategy - the GPS-only baseline, or Algorithm 8.1 / 8.2 on the
// UAV's own camera frames (the camera is switched on for the vision stage only).
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "swarmsim/agent/agent.h"
#include "swarmsim/landing/landing_agent.h"

namespace swarmsim::landing {

/// The module's parameters (modules[].params of a `landing` module).
struct LandingModuleParams {
  Strategy strategy = Strategy::kAdaptive;  ///< how the UAVs land
  bool start_on_ground = true;              ///< arm and climb (false: taken over in the air)
  double altitude_m = 20.0;                 ///< approach altitude above the pad, m
  double speed_mps = 5.0;                   ///< approach speed, m/s
  fiducial::DetectorParams detector;        ///< AprilTag settings (high up)
  double low_quad_decimate = 2.0;           ///< AprilTag quad_decimate below low_below_m
  double low_below_m = 10.0;                ///< height below which low_quad_decimate applies, m
  double view_tan_half_short = 0.3124;      ///< tan(half the camera's shorter FOV) (45 x 34.7 deg)
  LandingParams landing;                    ///< Tables 8.1-8.2
  std::vector<fiducial::PadSpec> pads;      ///< surveyed pads (world.pads)
  bool trace_frames = false;                ///< log a `landing_frame` event per frame
};

/// The agent of one UAV, landing on pad `pad` (an index into params.pads).
class LandingModuleAgent : public agent::Agent {
 public:
  /// `params` is shared read-only configuration (the agents of one module).
  LandingModuleAgent(std::shared_ptr<const LandingModuleParams> params, int pad);

  void Step(const agent::Tick& tick, agent::Actions& act) override;
  bool Done() const override { return stage_ == Stage::kDone; }
  /// strategy, pad, landed, landing_time_s (thesis: from the first detection of
  /// the pad, GPS: from the land command, to the disarm), frames, frames without
  /// the pad, longest run of them, marker switches, aborted.
  nlohmann::json Metrics() const override;

 private:
  enum class Stage : std::uint8_t { kStart, kClimb, kApproach, kVision, kFinal, kDone };

  // Feeds one camera frame to the detector and the landing logic; sends its command.
  void OnFrame(const agent::Tick& tick, const camera_frame_t& frame, agent::Actions& act);

  std::shared_ptr<const LandingModuleParams> params_;  // module parameters
  const fiducial::PadSpec& pad_;                       // target pad
  Stage stage_ = Stage::kStart;                        // where the UAV is
  LandingParams landing_;          // Tables 8.1-8.2, handover resolved for this pad
  LandingAgent logic_;             // GPS / 8.1 / 8.2 logic
  PadDetector detector_high_;      // this UAV's own detector, high up
  PadDetector detector_low_;       // the same with the faster low-altitude decimation
  std::int64_t approach_ns_ = -1;  // go-to sent, ns
  std::int64_t land_ns_ = -1;      // final `land` sent, ns
  std::int64_t vision_ns_ = -1;    // camera switched on, ns
  std::int64_t disarmed_ns_ = -1;  // disarm seen, ns
};

}  // namespace swarmsim::landing
