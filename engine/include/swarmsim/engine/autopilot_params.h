// ArduCopter-like cascade autopilot gains and limits (the autopilot "model").
// Gains are in physical units (the controller outputs accelerations), so they
// are not ArduCopter's normalised PIDs; the structure and limits follow it.
#pragma once

namespace swarmsim::engine {

// Limits and gains of the position -> velocity -> acceleration -> attitude ->
// rate -> mixer cascade. Sources: ArduCopter 4.x parameter defaults where
// named (PSC_*, ATC_*, WPNAV_*, LAND_*), otherwise tuned in engine tests.
struct AutopilotParams {
  double position_rate_hz =
      50.0;  // guidance + position/velocity loops (attitude/rate loops run every physics step)
  double max_horizontal_speed_m_s = 15.0;  // ceiling for any commanded speed (thesis §7.2)
  double max_climb_rate_m_s = 2.5;         // WPNAV_SPEED_UP 250 cm/s
  double max_descent_rate_m_s = 1.5;       // WPNAV_SPEED_DN 150 cm/s
  double max_horizontal_accel_m_s2 = 2.5;  // WPNAV_ACCEL 250 cm/s^2
  double max_vertical_accel_m_s2 = 1.5;    // WPNAV_ACCEL_Z-like, m/s^2
  double max_tilt_rad = 0.6109;    // 35 deg (ANGLE_MAX is 30 deg; 35 leaves room for 15 m/s + wind)
  double pos_xy_p_1_s = 1.0;       // PSC_POSXY_P
  double pos_z_p_1_s = 1.0;        // PSC_POSZ_P
  double vel_xy_p_1_s = 2.0;       // PSC_VELXY_P (m/s^2 per m/s)
  double vel_xy_i_1_s2 = 1.0;      // PSC_VELXY_I
  double vel_xy_i_max_m_s2 = 3.0;  // integrator clamp (PSC_VELXY_IMAX-like)
  double vel_z_p_1_s = 4.0;        // vertical velocity P (PSC_VELZ_P 5 + ACCZ loop folded in)
  double vel_z_i_1_s2 = 2.0;       // vertical velocity I (PSC_ACCZ_I-like)
  double vel_z_i_max_m_s2 = 4.0;   // integrator clamp
  double drag_feedforward = 1.0;   // fraction of the still-air drag model fed forward
  double leash_xy_m = 4.0;         // max carrot lead horizontally (WPNAV leash)
  double leash_z_m = 1.0;          // max carrot lead vertically
  double angle_p_1_s = 4.5;        // ATC_ANG_RLL_P / ATC_ANG_PIT_P
  double yaw_angle_p_1_s = 2.5;    // ATC_ANG_YAW_P is 4.5; lower so tilt wins
  double rate_p_1_s = 20.0;        // roll/pitch rate loop (angular accel per rad/s error)
  double rate_i_1_s2 = 10.0;       // roll/pitch rate integrator
  double yaw_rate_p_1_s = 8.0;     // yaw rate loop
  double max_rate_rad_s = 3.0;     // roll/pitch rate limit (~170 deg/s)
  double max_yaw_rate_rad_s = 1.5;   // yaw rate limit (~86 deg/s)
  double waypoint_radius_m = 1.0;    // go-to completes inside this distance (WPNAV_RADIUS is 2 m)
  double takeoff_tolerance_m = 0.5;  // take-off completes this close to the altitude
  double land_final_altitude_m = 10.0;  // LAND_ALT_LOW: below it descend slowly
  double land_final_speed_m_s =
      0.35;                     // final descent (LAND_SPEED is 0.5; below the 0.5 touchdown bound)
  double disarm_delay_s = 1.0;  // on the ground this long after touchdown -> auto-disarm
  bool control_on_estimate = true;  // controller uses the GNSS/baro estimate (true) or truth
};

}  // namespace swarmsim::engine
