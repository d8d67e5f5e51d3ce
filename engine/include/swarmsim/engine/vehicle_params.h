// Multirotor model parameters (the immutable "model" of one airframe type).
#pragma once

#include <string>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::engine {

// One rotor of a multirotor.
struct RotorParams {
  Vec3 position_m = Vec3::Zero();  // hub position in the body FLU frame, m (z ignored)
  int spin = 1;                    // +1 counter-clockwise seen from above, -1 clockwise
};

// Rigid body, rotors, motors, drag and power of one airframe. Defaults are the
// Iris quadcopter of PX4 SITL (sitl_gazebo models/iris/iris.sdf, RotorS motor
// model).
struct VehicleParams {
  std::string name = "iris_quad_x";                  // preset name, for logs
  double mass_kg = 1.5;                              // total mass (Iris: 1.5)
  Vec3 inertia_kg_m2{0.029125, 0.029125, 0.055225};  // principal inertia, body axes (iris.sdf)
  std::vector<RotorParams> rotors;                   // rotor layout; empty = invalid
  double thrust_coefficient_n_s2 =
      8.54858e-6;                    // kf: thrust = kf * w^2, N/(rad/s)^2 (iris.sdf motorConstant)
  double moment_constant_m = 0.016;  // km: rotor drag torque = km * thrust, m (RotorS)
  double max_rotor_speed_rad_s = 1100.0;      // w_max (RotorS max_rot_velocity 838..1100)
  double idle_rotor_speed_rad_s = 100.0;      // armed spin (ArduCopter MOT_SPIN_ARM-like)
  double motor_time_constant_up_s = 0.0125;   // first-order lag when speeding up (RotorS)
  double motor_time_constant_down_s = 0.025;  // first-order lag when slowing down (RotorS)
  double rotor_drag_coefficient_n_s_m =
      8.06428e-5;                       // in-plane rotor drag = c * w * v_air_perp (RotorS)
  double body_drag_area_m2 = 0.02;      // Cd*A for body drag 0.5*rho*CdA*|v|v (estimate)
  double collision_radius_m = 0.25;     // collision sphere about the CoM (also rest height)
  double propulsion_efficiency = 0.75;  // shaft power / electrical power (ESC+motor estimate)
  double avionics_power_w = 5.0;        // constant electrical load while powered (estimate)
};

// Quad-X Iris preset: arms 0.255 m at 45 deg; ArduCopter motor order/spins.
VehicleParams IrisQuadXParams();

// Hexa-X preset (like the thesis's hexacopter): 2.5 kg, 6 rotors at 30+60k deg,
// arm 0.3 m; same motors as the Iris. Values are representative, not measured.
VehicleParams HexaXParams();

}  // namespace swarmsim::engine
