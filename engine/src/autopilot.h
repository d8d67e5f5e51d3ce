// ArduCopter-like cascade autopilot of one UAV, split into guidance (moves a
// "carrot" set-point: straight path with trapezoidal speed profile, or an
// acceleration-limited velocity set-point) and control:
//   position P -> velocity PI (+ accel and drag feed-forward) -> thrust vector
//   (tilt-limited) -> attitude P (quaternion error) -> body-rate PI ->
//   torque = I alpha + w x I w -> mixer (rotors.h).
// Model: AutopilotModel (params + airframe constants); data: AutopilotState.
#pragma once

#include "swarmsim/core/vec.h"
#include "swarmsim/engine/autopilot_params.h"
#include "swarmsim/engine/vehicle_params.h"

namespace swarmsim::engine {

struct AutopilotModel {
  AutopilotParams p;          // gains and limits
  double dt_s = 0.004;        // physics step (attitude and rate loops)
  double outer_dt_s = 0.02;   // guidance and position/velocity loop step
  int outer_every_ticks = 5;  // outer_dt_s / dt_s
  double mass_kg = 1.5;       // airframe mass
  double gravity_m_s2 = 9.80665;
  Vec3 inertia_kg_m2 = Vec3::Zero();    // principal inertia
  double drag_quadratic_n_s2_m2 = 0.0;  // 0.5 rho CdA (still-air model for feed-forward)
  double drag_linear_n_s_m = 0.0;       // c_rd * n * w_hover (rotor drag at hover)
  double max_thrust_n = 0.0;            // all rotors at w_max
  double tan_max_tilt = 0.0;            // tan(p.max_tilt_rad)
};

AutopilotModel MakeAutopilotModel(const AutopilotParams& p, const VehicleParams& v, double dt_s,
                                  int outer_every_ticks, double gravity_m_s2,
                                  double air_density_kg_m3);

// What the controller knows about its own vehicle.
struct NavState {
  Vec3 position_m = Vec3::Zero();       // ENU (estimate or truth)
  Vec3 velocity_m_s = Vec3::Zero();     // ENU
  Quat attitude = Quat::Identity();     // body -> world
  Vec3 rate_body_rad_s = Vec3::Zero();  // body rates
  bool position_valid = true;           // false after GNSS loss: no horizontal position feedback
  bool on_ground = false;               // resting on something: integrators are held at zero
};

// The moving set-point.
struct Carrot {
  Vec3 p_m = Vec3::Zero(), v_m_s = Vec3::Zero(), a_m_s2 = Vec3::Zero();
};

enum class GuidanceKind { kPath, kVelocity };

struct AutopilotState {
  Carrot sp;  // current set-point
  GuidanceKind kind = GuidanceKind::kVelocity;
  Vec3 path_start_m = Vec3::Zero(), path_dir = Vec3::Zero();  // straight path
  double path_length_m = 0.0, path_s_m = 0.0, path_sdot_m_s = 0.0;
  double path_speed_m_s = 0.0, path_accel_m_s2 = 0.0;
  Vec3 v_target_m_s = Vec3::Zero();            // kVelocity target
  double yaw_sp_rad = 0.0;                     // heading set-point
  Vec3 vel_integrator_m_s2 = Vec3::Zero();     // velocity-loop integrator
  Vec3 rate_integrator_rad_s2 = Vec3::Zero();  // rate-loop integrator
  Vec3 thrust_vector_n = Vec3::Zero();         // output of the position/velocity loop
  double yaw_cos = 1.0, yaw_sin = 0.0;         // heading set-point as a unit vector (outer rate)
  bool outer_valid = false;                    // thrust_vector_n computed for the current set-point
};

// Output of the controller.
struct ControlOutput {
  double thrust_n = 0.0;               // total thrust along body z
  Vec3 torque_body_nm = Vec3::Zero();  // body torque
};

// Puts the carrot at the vehicle, at rest (hold here).
void ResetCarrot(const NavState& nav, AutopilotState& s);
// Starts a straight path from the current carrot to `target_m` at `speed_m_s`
// (limited per axis by the climb/descent/horizontal limits).
void StartPath(const AutopilotModel& m, const Vec3& target_m, double speed_m_s, AutopilotState& s);
// Switches to an acceleration-limited velocity set-point.
void StartVelocity(const Vec3& v_target_m_s, AutopilotState& s);
// Advances the carrot by one step.
void UpdateGuidance(const AutopilotModel& m, const NavState& nav, AutopilotState& s);
// Position/velocity loop (outer rate): carrot -> thrust vector (world, N).
void UpdatePositionLoop(const AutopilotModel& m, const NavState& nav, AutopilotState& s);
// Attitude and rate loops (every physics step): thrust vector -> thrust and torque.
ControlOutput UpdateAttitudeLoop(const AutopilotModel& m, const NavState& nav, AutopilotState& s);
// True when the path carrot has reached its end.
bool PathDone(const AutopilotState& s);

}  // namespace swarmsim::engine
