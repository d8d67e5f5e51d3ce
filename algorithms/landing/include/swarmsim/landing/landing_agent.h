// Per-UAV landing logic: the GPS-only baseline, Algorithm 8.1 (static) and
// Algorithm 8.2 (adaptive) of the thesis, driving the engine through
// velocity set-points and a final `land`. Library only: the caller feeds it
// the UAV's own estimate and its camera frames' detections, and sends the
// commands it returns; it never sees ground truth.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "swarmsim/engine/command.h"
#include "swarmsim/engine/state.h"
#include "swarmsim/landing/landing_params.h"
#include "swarmsim/landing/pad_detector.h"

namespace swarmsim::landing {

// Which strategy an agent flies.
enum class Strategy : std::uint8_t {
  kGpsOnly,   // fly to the pad's coordinates on the estimate, then `land`
  kStatic,    // Algorithm 8.1
  kAdaptive,  // Algorithm 8.2
};

// Where the agent is in its landing.
enum class Phase : std::uint8_t {
  kTracking,    // marker(s) in view: move or descend
  kSearching,   // no marker: loiter (8.1) or recovery climb (8.2)
  kFinal,       // below z1 (or lost the marker just above it): the autopilot lands
  kAborted,     // 30 s without a marker: GPS landing
  kGpsLanding,  // GPS-only baseline
};

// Per-run counters (the metrics that the agent itself can know).
struct LandingCounters {
  std::int32_t frames = 0;               // frames processed
  std::int32_t frames_without = 0;       // frames without a marker of the target pad
  std::int32_t longest_gap_frames = 0;   // longest run of frames without one
  std::int32_t marker_switches = 0;      // changes of the reference marker
  bool aborted = false;                  // timed out to a GPS landing
  std::int64_t first_detection_ns = -1;  // when a marker of the pad was first seen, ns; -1 = never
};

// One UAV's landing agent (state; parameters are passed to each call).
class LandingAgent {
 public:
  // Agent for pad `pad_id` at (pad_x_m, pad_y_m, pad_z_m) ENU (its surveyed
  // position, as a real mission would know it).
  LandingAgent(Strategy strategy, int pad_id, double pad_x_m, double pad_y_m, double pad_z_m);

  // Called once per camera frame (for kGpsOnly: once per exchange step, with
  // `fixes` empty) with the UAV's estimate; returns the command to send now,
  // if any.
  std::optional<engine::Command> Step(const LandingParams& params, const engine::UavState& estimate,
                                      const std::vector<MarkerFix>& fixes);

  // Current phase.
  Phase CurrentPhase() const { return phase_; }
  // Counters so far.
  const LandingCounters& Counters() const { return counters_; }
  // The reference tag id (-1 if none yet).
  int ReferenceTag() const { return reference_tag_; }
  // The landing point P(x, y, z) of the last frame with the pad, level ENU axes at the UAV, m.
  std::array<double, 3> LastOffsetM() const { return {last_x_m_, last_y_m_, last_height_m_}; }
  // The last frame showed a marker of the target pad.
  bool LastFrameSawPad() const { return counters_.frames > 0 && gap_frames_ == 0; }

 private:
  // Reference marker among `fixes` of the pad per Algorithm 8.1 / 8.2; -1 if none.
  int ChooseReference(const std::vector<MarkerFix>& fixes, double height_m);

  Strategy strategy_;                   // which strategy
  int pad_id_;                          // target pad
  double pad_x_m_, pad_y_m_, pad_z_m_;  // surveyed pad position, m
  Phase phase_;                         // current phase
  std::int64_t last_seen_ns_ = -1;      // last frame with a marker of the pad (or the start), ns
  std::map<int, double> activation_m_;  // Alg. 8.2: height at which each tag was first seen, m
  int reference_tag_ = -1;              // tag currently steered on
  double last_height_m_ = 1e9;          // last height above the pad from vision, m
  double last_x_m_ = 0.0;               // last landing point east of the UAV (level axes), m
  double last_y_m_ = 0.0;               // last landing point north of the UAV (level axes), m
  bool last_inside_ = false;            // last fix was inside the virtual border
  double last_dist_m_ = 1e9;          // horizontal distance to the landing point at the last fix, m
  double last_pad_est_x_m_ = 0.0;     // pad position in the estimate frame at the last fix, east, m
  double last_pad_est_y_m_ = 0.0;     // same, north, m
  double recovery_target_z_m_ = 0.0;  // Alg. 8.2: estimate z to climb to, m
  bool sent_final_ = false;           // GPS baseline: `land` already sent
  std::int32_t gap_frames_ = 0;       // current run of frames without a marker
  std::uint64_t next_id_ = 1;         // command ids
  LandingCounters counters_;          // metrics
};

// Names for logs ("tracking", "searching", ...).
const char* PhaseName(Phase phase);

}  // namespace swarmsim::landing
