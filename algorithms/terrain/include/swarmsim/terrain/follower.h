// Terrain following (thesis §7.2, Fig. 7.9): every T_s a PD controller on the
// vertical speed (eq. 7.6) tracks a reference altitude taken from the DEM at a
// look-ahead point plus the wanted height above the ground; the horizontal
// velocity points at the current waypoint (eq. 7.7) and drops to 0 while the
// vertical speed exceeds a share of its maximum.
#pragma once

#include "swarmsim/core/vec.h"
#include "swarmsim/world/dem.h"

namespace swarmsim::terrain {

// Controller parameters (thesis defaults, §7.3.1).
struct FollowParams {
  double period_s = 0.2;             // T_s: velocity update period [s] (ArduCopter: 200 ms)
  double kp = 1.5;                   // K_p: proportional gain [1/s]
  double kd = 1.9;                   // K_d: derivative gain [-]
  double max_vertical_mps = 5.0;     // max_v_ver: |v_z| limit [m/s]
  double max_horizontal_mps = 15.0;  // max_v_hor: horizontal speed toward the waypoint [m/s]
  double stop_fraction = 0.9;        // horizontal speed 0 while |v_z| > this x max_v_ver
  double look_ahead_m = 8.0;         // reference taken this far ahead along the direction [m]
  double brake_decel_mps2 = 2.5;  // approach: speed <= sqrt(2 a d) to stop at the waypoint [m/s^2]
};

// Controller memory between updates.
struct FollowState {
  bool has_previous = false;      // e[t-1] valid
  double previous_error_m = 0.0;  // e[t-1] [m]
};

// One update's inputs and output.
struct FollowStep {
  double reference_m = 0.0;              // ground at the look-ahead point + wanted height [m]
  double error_m = 0.0;                  // e[t] = reference - altitude [m]
  Vec3 velocity_mps = Vec3::Zero();       // ENU velocity set-point [m/s]
  bool horizontal_stopped = false;       // the |v_z| switch held the UAV
};

// One controller update for a UAV at `position_m` (ENU) flying toward
// `target_xy_m` at `height_agl_m` above the ground of `dem`. Updates `state`.
FollowStep FollowUpdate(const FollowParams& params, const world::DemGrid& dem,
                        const Vec3& position_m, const Vec2& target_xy_m, double height_agl_m,
                        FollowState& state);

// The PD law alone (eq. 7.6 with the |v_z| limit): vertical speed [m/s] for
// error `error_m` [m]; updates `state`. Used by FollowUpdate and the step-response tuning.
double VerticalSpeed(const FollowParams& params, double error_m, FollowState& state);

}  // namespace swarmsim::terrain
