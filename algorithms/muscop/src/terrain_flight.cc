#include "swarmsim/muscop/terrain_flight.h"

#include <cmath>
#include <utility>

#include "swarmsim/agent/commands.h"
#include "swarmsim/core/check.h"
#include "swarmsim/uav_state_t.hpp"

namespace swarmsim::muscop {

TerrainFlight::TerrainFlight(const TerrainFollowingParams& params,
                             std::shared_ptr<const world::DemGrid> dem)
    : params_(params.follow), dem_(std::move(dem)), period_ns_(params.period_ns) {
  SWARMSIM_DEMAND(dem_ != nullptr && period_ns_ > 0);
  params_.period_s = NsToSeconds(period_ns_);
}

double TerrainFlight::GroundM(double x_m, double y_m) const {
  return world::HeightAt(*dem_, x_m, y_m);
}

void TerrainFlight::FlyTo(const Vec3& target_m) {
  target_m_ = target_m;
  active_ = true;
}

void TerrainFlight::Step(const agent::Tick& tick, agent::Actions& act) {
  if (!active_) return;
  // Stop time on every tick, not only on updates: the UAV's own speed while it follows
  // the velocity set-points.
  if (tick.own.mode == uav_state_t::MODE_VELOCITY &&
      NormXy(tick.own.velocity_mps) < kStoppedBelowMps) {
    stopped_ns_ += tick.t_end_ns - tick.t_begin_ns;
  }
  if (next_update_ns_ < tick.t_begin_ns) next_update_ns_ = tick.t_begin_ns;
  if (next_update_ns_ >= tick.t_end_ns) return;
  const Vec3& p = tick.own.position_m;
  const terrain::FollowStep step =
      terrain::FollowUpdate(params_, *dem_, p, target_m_.head<2>(), target_m_.z(), state_);
  act.Command(next_update_ns_, agent::VelocityCommand(step.velocity_mps));
  next_update_ns_ += period_ns_;
  // Figures, one sample per update (the thesis measures every 200 ms).
  const double error_m = GroundM(p.x(), p.y()) + target_m_.z() - p.z();
  ++samples_;
  error_sum_m_ += error_m;
  error_sq_sum_m2_ += error_m * error_m;
  max_abs_error_m_ = std::max(max_abs_error_m_, std::fabs(error_m));
  within_5m_ += std::fabs(error_m) < 5.0;
  switch_updates_ += step.horizontal_stopped;
  if (has_last_z_) vertical_distance_m_ += std::fabs(p.z() - last_z_m_);
  last_z_m_ = p.z();
  has_last_z_ = true;
}

bool TerrainFlight::Reached(const agent::OwnState& own, double tolerance_m) const {
  const double d = NormXy(own.position_m - target_m_);
  return d < tolerance_m && NormXy(own.velocity_mps) < kStoppedBelowMps;
}

nlohmann::json TerrainFlight::Metrics() const {
  const double n = static_cast<double>(samples_);
  const double mean = samples_ > 0 ? error_sum_m_ / n : 0.0;
  const double var =
      samples_ > 1 ? std::max(0.0, (error_sq_sum_m2_ - n * mean * mean) / (n - 1)) : 0.0;
  return {{"samples", samples_},
          {"error_mean_m", mean},
          {"error_sigma_m", std::sqrt(var)},
          {"error_max_abs_m", max_abs_error_m_},
          {"within_5m", samples_ > 0 ? static_cast<double>(within_5m_) / n : 0.0},
          {"vertical_distance_m", vertical_distance_m_},
          {"stopped_s", NsToSeconds(stopped_ns_)},
          {"switch_held_s", static_cast<double>(switch_updates_) * params_.period_s},
          {"look_ahead_m", params_.look_ahead_m}};
}

}  // namespace swarmsim::muscop
