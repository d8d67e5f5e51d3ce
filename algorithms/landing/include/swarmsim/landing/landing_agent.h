// Per-UAV vision landing logic: Algorithm 8.1 (static) and Algorithm 8.2
// (adaptive) of the thesis §8.1, driving the autopilot through velocity set-points
// and a final `land` (uav_command_t, swarmsim/agent/commands.h). Library only:
// the caller feeds it the UAV's own estimate and its camera frames' detections,
// and sends the commands it returns; it never sees ground truth.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/time.h"
#include "swarmsim/core/vec.h"
#include "swarmsim/fiducial/pad.h"
#include "swarmsim/landing/landing_params.h"
#include "swarmsim/landing/pad_detector.h"
#include "swarmsim/uav_command_t.hpp"

namespace swarmsim::landing {

/// Where the agent is in its vision landing.
enum class Phase : std::uint8_t {
  kTracking,   ///< marker(s) in view: move or descend
  kSearching,  ///< no marker: loiter (8.1) or recovery climb (8.2)
  kFinal,      ///< below z1 (or lost the marker just above it): the autopilot lands
  kAborted,    ///< abort_after without a marker: GPS landing
};

/// Names of Phase for logs: "tracking", "searching", "final", "aborted".
const EnumTable<Phase>& PhaseNames();

/// Per-run counters (the metrics the agent itself can know).
struct LandingCounters {
  std::int32_t frames = 0;              ///< frames processed
  std::int32_t frames_without = 0;      ///< frames without a marker of the target pad
  std::int32_t longest_gap_frames = 0;  ///< longest run of frames without one
  std::int32_t marker_switches = 0;     ///< changes of the reference marker
  bool aborted = false;                 ///< timed out to a GPS landing
  TimeNs first_detection_ns = -1;       ///< when a marker of the pad was first seen; -1 = never
};

/// The handover height of LandingParams::handover_below_m = -1 (auto) for `pad`: 0 (vision
/// down to z1) if the pad's smallest marker, centred, fits the view at `z1_m` at any
/// heading (three_marker pads), else 0.6 m (hand over when centred, before the marker
/// leaves the view). `tan_half_short_fov`: camera::TanHalfShortFov of the camera [m].
double AutoHandoverBelowM(const fiducial::PadSpec& pad, double z1_m, double tan_half_short_fov);

/// One UAV's vision landing (state; parameters are passed to each call).
class LandingAgent {
 public:
  /// Agent for pad `pad_id` whose landing point is `pad_m` (ENU [m], its surveyed
  /// position, as a real mission would know it). `strategy` is kStatic or kAdaptive
  /// (the GPS baseline needs no vision; aborts otherwise).
  LandingAgent(Strategy strategy, int pad_id, const Vec3& pad_m);

  /// Called once per camera frame taken at `t_ns` with the UAV's position estimate
  /// `position_m` (ENU [m]), its attitude estimate at exposure (body FLU -> ENU) and
  /// the frame's detections; returns the command to send now, if any (VELOCITY or
  /// LAND, command_id counting from 1). `params.handover_below_m` must be resolved (>= 0).
  std::optional<uav_command_t> Step(const LandingParams& params, TimeNs t_ns,
                                    const Vec3& position_m, const Quat& attitude,
                                    const std::vector<MarkerFix>& fixes);

  /// Current phase.
  Phase CurrentPhase() const { return phase_; }
  /// Counters so far.
  const LandingCounters& Counters() const { return counters_; }
  /// The reference tag id (-1 if none yet).
  int ReferenceTag() const { return reference_tag_; }
  /// The landing point P(x, y, z) of the last frame with the pad, level ENU axes at the
  /// UAV, z = height above it [m].
  Vec3 LastOffsetM() const { return last_offset_m_; }
  /// Height above the pad from vision's last frame with the pad; none before the first.
  std::optional<double> VisionHeightM() const;
  /// The last frame showed a marker of the target pad.
  bool LastFrameSawPad() const { return counters_.frames > 0 && gap_frames_ == 0; }

 private:
  // Reference marker among `fixes` of the pad per Algorithm 8.1 / 8.2; -1 if none.
  int ChooseReference(const std::vector<MarkerFix>& fixes, double height_m);
  // A VELOCITY command (ENU [m/s]) with the next command id.
  uav_command_t Velocity(double vx_mps, double vy_mps, double vz_mps);
  // A LAND command with the next command id.
  uav_command_t Land();

  Strategy strategy_;                   // which strategy
  int pad_id_;                          // target pad
  Vec3 pad_m_;                          // surveyed landing point, ENU [m]
  Phase phase_ = Phase::kSearching;     // current phase
  TimeNs last_seen_ns_ = -1;            // last frame with a marker of the pad (or the start)
  std::map<int, double> activation_m_;  // Alg. 8.2: height at which each tag was first seen [m]
  int reference_tag_ = -1;              // tag currently steered on
  Vec3 last_offset_m_ = Vec3(0.0, 0.0, 1e9);  // landing point at the last fix, level axes [m]
  double last_dist_m_ = 1e9;          // horizontal distance to the landing point at the last fix
  Vec2 last_pad_est_m_ = Vec2::Zero();  // pad position in the estimate frame at the last fix [m]
  double recovery_target_z_m_ = 0.0;  // Alg. 8.2: estimate z to climb to [m]
  std::int32_t gap_frames_ = 0;       // current run of frames without a marker
  std::int64_t next_id_ = 1;          // command ids
  LandingCounters counters_;          // metrics
};

}  // namespace swarmsim::landing
