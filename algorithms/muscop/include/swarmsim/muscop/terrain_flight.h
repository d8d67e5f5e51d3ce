// Terrain following for one MUSCOP agent (thesis §7.2; docs/terrain.md): instead of
// go-to commands, every T_s the agent sends its autopilot a velocity set-point from
// the terrain follower (swarmsim/terrain/follower.h), computed on its own estimate
// and the DEM of the scenario (world.dem). A waypoint's z is its height above the
// ground. Also keeps the figures of the flight: altitude error, vertical distance.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>

#include "swarmsim/agent/agent.h"
#include "swarmsim/core/vec.h"
#include "swarmsim/muscop/muscop_params.h"
#include "swarmsim/terrain/follower.h"
#include "swarmsim/world/dem.h"

namespace swarmsim::muscop {

/// Horizontal speed below which the figures count the UAV as stopped [m/s] (the
/// speed Reached also calls nearly still).
inline constexpr double kStoppedBelowMps = 1.0;

/// One UAV's terrain-following flight control.
class TerrainFlight {
 public:
  /// `params.period_ns` paces the updates; `dem` must not be null; it is shared by the
  /// agents of the process (read-only).
  TerrainFlight(const TerrainFollowingParams& params, std::shared_ptr<const world::DemGrid> dem);

  /// Ground height under (x, y) on the map [m].
  double GroundM(double x_m, double y_m) const;
  /// Flies toward target (x, y ENU [m]) at target z [m] above the ground, from the next Step on.
  void FlyTo(const Vec3& target_m);
  /// Stops sending velocity commands (before a landing).
  void Stop() { active_ = false; }
  /// True between FlyTo and Stop.
  bool Active() const { return active_; }
  /// Every T_s inside the window: one controller update on the own estimate, one
  /// VELOCITY command; records the figures. Does nothing while not active.
  void Step(const agent::Tick& tick, agent::Actions& act);
  /// The target is horizontally within `tolerance_m` and the UAV nearly still (< 1 m/s).
  bool Reached(const agent::OwnState& own, double tolerance_m) const;
  /// Figures of the flight: error samples (own position: wanted minus actual height
  /// above the ground, by the estimate), their mean, sigma and share within 5 m,
  /// vertical distance flown, `stopped_s` (time in velocity mode with a horizontal speed
  /// below kStoppedBelowMps, on the estimate, summed over the ticks) and `switch_held_s`
  /// (updates × T_s in which the |v_z| switch commanded zero horizontal speed; the UAV
  /// brakes while held but need not stop).
  nlohmann::json Metrics() const;

 private:
  terrain::FollowParams params_;
  std::shared_ptr<const world::DemGrid> dem_;
  terrain::FollowState state_;
  Vec3 target_m_ = Vec3::Zero();
  bool active_ = false;
  TimeNs next_update_ns_ = -1;
  TimeNs period_ns_;
  // Figures.
  std::int64_t samples_ = 0, within_5m_ = 0, switch_updates_ = 0;
  TimeNs stopped_ns_ = 0;
  double error_sum_m_ = 0, error_sq_sum_m2_ = 0, max_abs_error_m_ = 0;
  double vertical_distance_m_ = 0, last_z_m_ = 0;
  bool has_last_z_ = false;
};

}  // namespace swarmsim::muscop
