// LandingAgent: Algorithms 8.1 and 8.2 and the GPS-only baseline.
#include "swarmsim/landing/landing_agent.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmsim::landing {
namespace {

// The landing point `b` (body axes) in level ENU axes at the UAV: attitude * b.
Vec3 Level(const Quat& attitude, const Vec3& b) { return attitude * b; }

constexpr double kDeg = std::numbers::pi / 180.0;

engine::Command Velocity(double vx, double vy, double vz, std::uint64_t id) {
  engine::Command c;
  c.type = engine::CommandType::kVelocity;
  c.id = id;
  c.velocity_m_s = {vx, vy, vz};
  return c;
}

engine::Command Land(std::uint64_t id) {
  engine::Command c;
  c.type = engine::CommandType::kLand;
  c.id = id;
  return c;
}

}  // namespace

const char* PhaseName(Phase phase) {
  switch (phase) {
    case Phase::kTracking:
      return "tracking";
    case Phase::kSearching:
      return "searching";
    case Phase::kFinal:
      return "final";
    case Phase::kAborted:
      return "aborted";
    case Phase::kGpsLanding:
      return "gps_landing";
  }
  return "?";
}

LandingAgent::LandingAgent(Strategy strategy, int pad_id, double pad_x_m, double pad_y_m,
                           double pad_z_m)
    : strategy_(strategy),
      pad_id_(pad_id),
      pad_x_m_(pad_x_m),
      pad_y_m_(pad_y_m),
      pad_z_m_(pad_z_m),
      phase_(strategy == Strategy::kGpsOnly ? Phase::kGpsLanding : Phase::kSearching) {}

int LandingAgent::ChooseReference(const std::vector<MarkerFix>& fixes, double height_m) {
  if (strategy_ == Strategy::kStatic) {
    const int i = SelectSmallestMarker(fixes, pad_id_);  // Alg. 8.1 line 11
    return i < 0 ? -1 : fixes[i].tag_id;
  }
  // Alg. 8.2 lines 11-18: remember the height at which each marker was first
  // seen (its activation level). A marker is usable once the UAV is below half
  // its activation level (section 8.1: "only switch ... when its current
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

std::optional<engine::Command> LandingAgent::Step(const LandingParams& p,
                                                  const engine::UavState& est,
                                                  const std::vector<MarkerFix>& fixes) {
  if (last_seen_ns_ < 0) last_seen_ns_ = est.t_ns;
  if (phase_ == Phase::kFinal || phase_ == Phase::kAborted) return std::nullopt;
  if (phase_ == Phase::kGpsLanding) {
    // Baseline: fly to the surveyed coordinates on the estimate, then land.
    if (sent_final_) return std::nullopt;
    const double dx = pad_x_m_ - est.position_m.x(), dy = pad_y_m_ - est.position_m.y();
    if (std::hypot(dx, dy) > 0.3) {
      const double speed = std::min(2.0, std::hypot(dx, dy));
      const double n = std::hypot(dx, dy);
      return Velocity(speed * dx / n, speed * dy / n, 0.0, next_id_++);
    }
    sent_final_ = true;
    return Land(next_id_++);
  }

  ++counters_.frames;
  double height_m = est.position_m.z() - pad_z_m_;  // estimate, until vision says better
  // Height for the activation levels: vision's if any marker of the pad is seen.
  for (const MarkerFix& f : fixes) {
    if (f.pad_id == pad_id_) {
      height_m = -Level(est.attitude, f.landing_point_body_m).z();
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
    if (last_height_m_ <= p.handover_below_m && last_dist_m_ <= 2.0 * p.handover_radius_m) {
      phase_ = Phase::kFinal;
      return Land(next_id_++);
    }
    if (static_cast<double>(est.t_ns - last_seen_ns_) * 1e-9 > p.abort_after_s) {
      phase_ = Phase::kAborted;
      counters_.aborted = true;
      return Land(next_id_++);  // GPS landing
    }
    if (strategy_ == Strategy::kAdaptive) {
      if (phase_ != Phase::kSearching) recovery_target_z_m_ = est.position_m.z() + p.recovery_climb_m;
      phase_ = Phase::kSearching;
      const double climb =
          est.position_m.z() < recovery_target_z_m_ ? p.v3 * p.vertical_full_scale_m_s : 0.0;
      // Recovery: climb 1 m; swarmsim addition: drift back towards where the
      // pad was last seen (estimate frame) at v2.
      double vx = 0.0, vy = 0.0;
      const double dx = last_pad_est_x_m_ - est.position_m.x(),
                   dy = last_pad_est_y_m_ - est.position_m.y();
      const double d = std::hypot(dx, dy);
      if (last_height_m_ < 1e8 && d > 0.05) {
        const double v = std::min(p.v2 * p.horizontal_full_scale_m_s, d);
        vx = v * dx / d, vy = v * dy / d;
      }
      return Velocity(vx, vy, climb, next_id_++);
    }
    phase_ = Phase::kSearching;
    return Velocity(0.0, 0.0, 0.0, next_id_++);  // loiter
  }

  gap_frames_ = 0;
  last_seen_ns_ = est.t_ns;
  if (counters_.first_detection_ns < 0) counters_.first_detection_ns = est.t_ns;
  if (tag != reference_tag_ && reference_tag_ >= 0) ++counters_.marker_switches;
  reference_tag_ = tag;
  phase_ = Phase::kTracking;
  // P(x, y, z): the landing point in a level frame (ENU axes at the UAV).
  const Vec3 level = Level(est.attitude, ref->landing_point_body_m);
  const double x = level.x(), y = level.y(), z = -level.z();
  last_height_m_ = z;
  last_x_m_ = x;
  last_y_m_ = y;
  last_pad_est_x_m_ = est.position_m.x() + x;
  last_pad_est_y_m_ = est.position_m.y() + y;
  const double dist = std::hypot(x, y);
  last_dist_m_ = dist;
  // Below z1, or low and centred (swarmsim: with a 45 deg camera the 18 cm
  // marker leaves the view below ~0.5 m): the autopilot lands.
  if (z <= p.z1_m || (z <= p.handover_below_m && dist <= p.handover_radius_m)) {
    phase_ = Phase::kFinal;
    return Land(next_id_++);
  }
  const double alpha = (z > p.z2_m ? p.alpha_high_deg : p.alpha_low_deg) * kDeg;
  const double beta_x = std::abs(std::atan(x / z)), beta_y = std::abs(std::atan(y / z));
  last_inside_ = beta_x <= alpha && beta_y <= alpha;
  // Horizontal speed towards the pad: Table 8.2 (v1 far, v2 near; 8.1: 5 %),
  // swarmsim addition: no faster than dist * horizontal_gain_1_s, so that a
  // 5 Hz loop does not overshoot the shrinking virtual border.
  const double pct = strategy_ == Strategy::kStatic ? p.static_horizontal
                     : dist > p.near_distance_m     ? p.v1
                                                    : p.v2;
  const double speed = std::min(pct * p.horizontal_full_scale_m_s, dist * p.horizontal_gain_1_s);
  const double vx = dist > 1e-9 ? speed * x / dist : 0.0, vy = dist > 1e-9 ? speed * y / dist : 0.0;
  if (!last_inside_) return Velocity(vx, vy, 0.0, next_id_++);  // Move(x, y)
  double descent = p.static_descent;
  if (strategy_ == Strategy::kAdaptive) {
    descent =
        z > p.fast_descent_above_m ? std::min(p.fast_descent_max, z * p.fast_descent_per_m) : p.v3;
  }
  // Descend(speed); swarmsim addition: keep correcting horizontally while
  // descending (the autopilot's position hold follows the GNSS estimate, whose
  // drift would otherwise carry the UAV out of the border again).
  const double k = p.correct_while_descending ? 1.0 : 0.0;
  return Velocity(k * vx, k * vy, -descent * p.vertical_full_scale_m_s, next_id_++);
}

}  // namespace swarmsim::landing
