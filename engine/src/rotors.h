// Rotor/motor model and motor mixer of one airframe type: the "model" part is
// RotorModel (precomputed from VehicleParams and the physics step), the "data"
// part is RotorState.
//   thrust_i = kf w_i^2;  yaw torque_i = -spin_i km thrust_i
//   w_i' = (w_cmd_i - w_i) / tau (tau_up if speeding up, tau_down otherwise),
//          discretised exactly: w += (w_cmd - w)(1 - exp(-dt/tau))
//   rotor drag (body) = -c_rd (sum w_i) v_air_perp
//   shaft power = sum km kf w_i^3
#pragma once

#include <array>
#include <cstdint>

#include "swarmsim/core/vec.h"
#include "swarmsim/engine/vehicle_params.h"

namespace swarmsim::engine {

inline constexpr int kMaxRotors = 8;  // largest supported rotor count

struct RotorModel {
  int count = 0;                                  // rotors
  std::array<double, kMaxRotors> x_m{}, y_m{};    // hub positions, body FLU
  std::array<double, kMaxRotors> spin{};          // +1 CCW, -1 CW
  double kf = 0.0, km = 0.0;                      // thrust coefficient, moment constant
  double w_max = 0.0, w_idle = 0.0;               // rad/s
  double alpha_up = 0.0, alpha_down = 0.0;        // 1 - exp(-dt/tau)
  double rotor_drag = 0.0;                        // c_rd, N s/m per rad/s
  double thrust_min_n = 0.0, thrust_max_n = 0.0;  // per rotor at idle / max speed
  Eigen::Matrix<double, kMaxRotors, 4> mix =
      Eigen::Matrix<double, kMaxRotors, 4>::Zero();  // pseudo-inverse of the allocation matrix
};

// Builds the model for a physics step dt_s. Throws std::invalid_argument on a bad layout.
RotorModel MakeRotorModel(const VehicleParams& params, double dt_s);

struct RotorState {
  std::array<double, kMaxRotors> w_rad_s{};  // rotor speeds
  std::uint32_t failed_mask = 0;             // bit i set: rotor i produces nothing
};

// Body-frame wrench and shaft power of the rotors.
struct RotorWrench {
  Vec3 force_body_n = Vec3::Zero();    // thrust + rotor drag
  Vec3 torque_body_nm = Vec3::Zero();  // thrust moments + yaw drag torque
  double shaft_power_w = 0.0;
};

// Advances rotor speeds one step towards the commands (failed rotors stop at once).
void StepMotors(const RotorModel& model, const double* w_cmd_rad_s, RotorState& state);

// Wrench of the current rotor speeds for an air velocity in body axes.
RotorWrench ComputeRotorWrench(const RotorModel& model, const RotorState& state,
                               const Vec3& v_air_body_m_s);

// Mixer with saturation handling (attitude before thrust; yaw gives way first):
// converts total thrust (N) and body torque (N m) to rotor speed commands.
void Mix(const RotorModel& model, double thrust_n, const Vec3& torque_body_nm, double* w_cmd_rad_s);

}  // namespace swarmsim::engine
