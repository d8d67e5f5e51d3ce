// Rotor model and mixer.
#include "rotors.h"

#include <gtest/gtest.h>

#include <cmath>

#include "swarmsim/engine/vehicle_params.h"

namespace swarmsim::engine {
namespace {

// Runs the motors to steady state for the given command.
RotorWrench Settle(const RotorModel& m, const double* w_cmd) {
  RotorState s;
  for (int k = 0; k < 2000; ++k) StepMotors(m, w_cmd, s);
  return ComputeRotorWrench(m, s, Vec3::Zero());
}

TEST(Rotors, HoverThrustGivesEqualSpeedsAndNoTorque) {
  const VehicleParams v = IrisQuadXParams();
  const RotorModel m = MakeRotorModel(v, 0.004);
  double w[kMaxRotors];
  const double weight = v.mass_kg * 9.80665;
  Mix(m, weight, Vec3::Zero(), w);
  const double w_hover = std::sqrt(weight / (4 * v.thrust_coefficient_n_s2));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(w[i], w_hover, 1e-9);
  EXPECT_NEAR(w_hover, 656.0, 1.0);  // Iris hover speed
  const RotorWrench r = Settle(m, w);
  EXPECT_NEAR(r.force_body_n.z(), weight, 1e-6);
  EXPECT_NEAR(r.torque_body_nm.x(), 0.0, 1e-9);
  EXPECT_NEAR(r.torque_body_nm.z(), 0.0, 1e-9);
}

TEST(Rotors, MixerRoundTripsTorquesForEveryPreset) {
  for (const VehicleParams& v : {IrisQuadXParams(), HexaXParams()}) {
    const RotorModel m = MakeRotorModel(v, 0.004);
    double w[kMaxRotors];
    const Vec3 tau(0.3, -0.2, 0.05);
    Mix(m, v.mass_kg * 9.8, tau, w);
    const RotorWrench r = Settle(m, w);
    EXPECT_NEAR(r.torque_body_nm.x(), tau.x(), 1e-6) << v.name;
    EXPECT_NEAR(r.torque_body_nm.y(), tau.y(), 1e-6) << v.name;
    EXPECT_NEAR(r.torque_body_nm.z(), tau.z(), 1e-6) << v.name;
    EXPECT_NEAR(r.force_body_n.z(), v.mass_kg * 9.8, 1e-6) << v.name;
  }
}

TEST(Rotors, SaturationKeepsRollAndGivesUpThrustThenYaw) {
  const VehicleParams v = IrisQuadXParams();
  const RotorModel m = MakeRotorModel(v, 0.004);
  double w[kMaxRotors];
  const double max_thrust = 4 * m.thrust_max_n;
  Mix(m, max_thrust, {1.0, 0.0, 0.5}, w);  // full thrust + roll + yaw: cannot all fit
  const RotorWrench r = Settle(m, w);
  EXPECT_NEAR(r.torque_body_nm.x(), 1.0, 1e-6);  // roll kept
  EXPECT_LT(r.force_body_n.z(), max_thrust);     // thrust given up
  for (int i = 0; i < 4; ++i) EXPECT_LE(w[i], m.w_max + 1e-9);
  Mix(m, 0.5 * max_thrust, {0.0, 0.0, 50.0}, w);  // impossible yaw: scaled, thrust kept
  const RotorWrench y = Settle(m, w);
  EXPECT_NEAR(y.force_body_n.z(), 0.5 * max_thrust, 1e-6);
  EXPECT_GT(y.torque_body_nm.z(), 0.3);  // ~ 4 km (Fmax - Fmin) / 2 = 0.33 N m available
  EXPECT_LT(y.torque_body_nm.z(), 50.0);
}

TEST(Rotors, MotorLagFollowsTheTimeConstants) {
  const VehicleParams v = IrisQuadXParams();
  const RotorModel m = MakeRotorModel(v, 0.0005);
  RotorState s;
  const double cmd[kMaxRotors] = {800, 800, 800, 800};
  for (int k = 0; k < 25; ++k) StepMotors(m, cmd, s);  // 12.5 ms = tau_up
  EXPECT_NEAR(s.w_rad_s[0], 800 * (1 - std::exp(-1.0)), 1e-6);
  const double zero[kMaxRotors] = {};
  const double w0 = s.w_rad_s[0];
  for (int k = 0; k < 50; ++k) StepMotors(m, zero, s);  // 25 ms = tau_down
  EXPECT_NEAR(s.w_rad_s[0], w0 * std::exp(-1.0), 1e-6);
  s.failed_mask = 1u;
  StepMotors(m, cmd, s);
  EXPECT_EQ(s.w_rad_s[0], 0.0);
}

TEST(Rotors, RejectsBadLayouts) {
  VehicleParams v = IrisQuadXParams();
  v.rotors.resize(3);
  EXPECT_THROW(MakeRotorModel(v, 0.004), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim::engine
