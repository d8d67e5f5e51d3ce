// LandingAgent: Algorithms 8.1 and 8.2 (the thesis §8.1).
#include "swarmsim/landing/landing_agent.h"

#include <algorithm>
#include <cmath>

#include "swarmsim/agent/commands.h"
#include "swarmsim/core/angles.h"
#include "swarmsim/core/check.h"

namespace swarmsim::landing {

const EnumTable<Phase>& PhaseNames() {
  static const EnumTable<Phase> table{{Phase::kTracking, "tracking"},
                                      {Phase::kSearching, "searching"},
                                      {Phase::kFinal, "final"},
                                      {Phase::kAborted, "aborted"}};
  return table;
}

double AutoHandoverBelowM(const fiducial::PadSpec& pad, double z1_m, double tan_half_short_fov) {
  const double smallest_m = pad.markers.back().size_m;
  const double diagonal_m = fiducial::MarkerOuterWidthM(pad.family, smallest_m) * std::sqrt(2.0);
  const double view_m = 2.0 * z1_m * tan_half_short_fov;
  return diagonal_m <= view_m ? 0.0 : 0.6;
}

LandingAgent::LandingAgent(Strategy strategy, int pad_id, const Vec3& pad_m)
    : strategy_(strategy), pad_id_(pad_id), pad_m_(pad_m) {
  SWARMSIM_DEMAND(strategy != Strategy::kGpsOnly);
}

std::optional<double> LandingAgent::VisionHeightM() const {
  if (counters_.first_detection_ns < 0) return std::nullopt;
  return last_offset_m_.z();
}

uav_command_t LandingAgent::Velocity(double vx_mps, double vy_mps, double vz_mps) {
  uav_command_t c = agent::VelocityCommand(Vec3(vx_mps, vy_mps, vz_mps));
  c.command_id = next_id_++;
  return c;
}

uav_command_t LandingAgent::Land() {
  uav_command_t c = agent::SimpleCommand(uav_command_t::LAND);
  c.command_id = next_id_++;
  return c;
}

int LandingAgent::ChooseReference(const std::vector<MarkerFix>& fixes, double height_m) {
  if (strategy_ == Strategy::kStatic) {
    const int i = SelectSmallestMarker(fixes, pad_id_);  // Alg. 8.1 line 11
    return i < 0 ? -1 : fixes[i].tag_id;
  }
  // Alg. 8.2 lines 11-18: remember the height at which each marker was first
  // seen (its activation level). A marker is usable once the UAV is below half
  // its activation level (the thesis §8.1: "only switch ... when its current
  // altitude is lower than half of the activationLevel"); the reference is
  // the smallest usable marker in view, or, if none is usable yet, the
  // largest in view (the one first seen from highest up).
  int best = -1, largest = -1;
  double best_size = 1e300, largest_size = -1.0;
  for (const MarkerFix& f : fixes) {
    if (f.pad_id != pad_id_) continue;
    const double level = activation_m_.try_emplace(f.tag_id, height_m).first->second;
    if (height_m < level / 2.0 && f.size_m < best_size) best = f.tag_id, best_size = f.size_m;
    if (f.size_m > largest_size) largest = f.tag_id, largest_size = f.size_m;
  }
  return best >= 0 ? best : largest;
}

std::optional<uav_command_t> LandingAgent::Step(const LandingParams& p, TimeNs t_ns,
                                                const Vec3& position_m, const Quat& attitude,
                                                const std::vector<MarkerFix>& fixes) {
  SWARMSIM_DEMAND(p.handover_below_m >= 0.0);
  if (last_seen_ns_ < 0) last_seen_ns_ = t_ns;
  if (phase_ == Phase::kFinal || phase_ == Phase::kAborted) return std::nullopt;

  ++counters_.frames;
  double height_m = position_m.z() - pad_m_.z();  // estimate, until vision says better
  // Height for the activation levels: vision's if any marker of the pad is seen.
  for (const MarkerFix& f : fixes) {
    if (f.pad_id == pad_id_) {
      height_m = -(attitude * f.landing_point_body_m).z();
      break;
    }
  }
  const int tag = ChooseReference(fixes, height_m);
  const MarkerFix* ref = nullptr;
  for (const MarkerFix& f : fixes) {
    if (f.pad_id == pad_id_ && f.tag_id == tag) ref = &f;
  }

  if (ref == nullptr) {
    ++counters_.frames_without;
    ++gap_frames_;
    counters_.longest_gap_frames = std::max(counters_.longest_gap_frames, gap_frames_);
    // Lost low down while nearly centred: the marker no longer fits in the
    // view; hand over to the autopilot as at z1.
    if (last_offset_m_.z() <= p.handover_below_m && last_dist_m_ <= 2.0 * p.handover_radius_m) {
      phase_ = Phase::kFinal;
      return Land();
    }
    if (t_ns - last_seen_ns_ >= p.abort_after_ns) {
      phase_ = Phase::kAborted;
      counters_.aborted = true;
      return Land();  // GPS landing
    }
    if (strategy_ == Strategy::kAdaptive) {
      if (phase_ != Phase::kSearching) recovery_target_z_m_ = position_m.z() + p.recovery_climb_m;
      phase_ = Phase::kSearching;
      const double climb =
          position_m.z() < recovery_target_z_m_ ? p.v3 * p.vertical_full_scale_m_s : 0.0;
      // Recovery: climb 1 m; swarmsim addition: drift back towards where the
      // pad was last seen (estimate frame) at v2.
      double vx = 0.0, vy = 0.0;
      const double dx = last_pad_est_m_.x() - position_m.x(),
                   dy = last_pad_est_m_.y() - position_m.y();
      const double d = std::hypot(dx, dy);
      if (counters_.first_detection_ns >= 0 && d > 0.05) {
        const double v = std::min(p.v2 * p.horizontal_full_scale_m_s, d);
        vx = v * dx / d, vy = v * dy / d;
      }
      return Velocity(vx, vy, climb);
    }
    phase_ = Phase::kSearching;
    return Velocity(0.0, 0.0, 0.0);  // loiter
  }

  gap_frames_ = 0;
  last_seen_ns_ = t_ns;
  if (counters_.first_detection_ns < 0) counters_.first_detection_ns = t_ns;
  if (tag != reference_tag_ && reference_tag_ >= 0) ++counters_.marker_switches;
  reference_tag_ = tag;
  phase_ = Phase::kTracking;
  // P(x, y, z): the landing point in a level frame (ENU axes at the UAV), z the height.
  const Vec3 level = attitude * ref->landing_point_body_m;
  const double x = level.x(), y = level.y(), z = -level.z();
  last_offset_m_ = Vec3(x, y, z);
  last_pad_est_m_ = Vec2(position_m.x() + x, position_m.y() + y);
  const double dist = std::hypot(x, y);
  last_dist_m_ = dist;
  // Below z1, or low and centred (swarmsim: with a 45 deg camera the 18 cm
  // marker leaves the view below ~0.5 m): the autopilot lands.
  if (z <= p.z1_m || (z <= p.handover_below_m && dist <= p.handover_radius_m)) {
    phase_ = Phase::kFinal;
    return Land();
  }
  const double alpha = DegToRad(z > p.z2_m ? p.alpha_high_deg : p.alpha_low_deg);
  const double beta_x = std::abs(std::atan(x / z)), beta_y = std::abs(std::atan(y / z));
  const bool inside = beta_x <= alpha && beta_y <= alpha;
  // Horizontal speed towards the pad: Table 8.2 (v1 far, v2 near; 8.1: 5 %),
  // swarmsim addition: no faster than dist * horizontal_gain_1_s, so that a
  // 5 Hz loop does not overshoot the shrinking virtual border.
  const double pct = strategy_ == Strategy::kStatic ? p.static_horizontal
                     : dist > p.near_distance_m     ? p.v1
                                                    : p.v2;
  const double speed = std::min(pct * p.horizontal_full_scale_m_s, dist * p.horizontal_gain_1_s);
  const double vx = dist > 1e-9 ? speed * x / dist : 0.0, vy = dist > 1e-9 ? speed * y / dist : 0.0;
  if (!inside) return Velocity(vx, vy, 0.0);  // Move(x, y)
  double descent = p.static_descent;
  if (strategy_ == Strategy::kAdaptive) {
    descent =
        z > p.fast_descent_above_m ? std::min(p.fast_descent_max, z * p.fast_descent_per_m) : p.v3;
  }
  // Descend(speed); swarmsim addition: keep correcting horizontally while
  // descending (the autopilot's position hold follows the GNSS estimate, whose
  // drift would otherwise carry the UAV out of the border again).
  const double k = p.correct_while_descending ? 1.0 : 0.0;
  return Velocity(k * vx, k * vy, -descent * p.vertical_full_scale_m_s);
}

}  // namespace swarmsim::landing
