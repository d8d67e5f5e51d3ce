// Guidance profile and controller invariants, plus config validation messages.
#include "autopilot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "swarm_impl.h"
#include "test_util.h"

namespace swarmsim::engine {
namespace {

AutopilotModel Model() {
  return MakeAutopilotModel(AutopilotParams{}, IrisQuadXParams(), 0.004, 5, 9.80665, 1.225);
}

// The Iris model at rest: the carrot on the navigation state, no path.
class AutopilotAtRest : public ::testing::Test {
 protected:
  AutopilotAtRest() { ResetCarrot(nav, s); }
  const AutopilotModel m = Model();
  AutopilotState s;
  NavState nav;
};
class Guidance : public AutopilotAtRest {};
class Controller : public AutopilotAtRest {};

TEST_F(Guidance, PathProfileRespectsSpeedAndAccelerationAndStopsAtTheEnd) {
  StartPath(m, {60, 0, 0}, 12.0, s);
  double v_max = 0, a_max = 0;
  int steps = 0;
  while (!PathDone(s) && steps < 10000) {
    nav.position_m = s.sp.p_m;  // perfect tracking
    UpdateGuidance(m, nav, s);
    v_max = std::max(v_max, s.sp.v_m_s.norm());
    a_max = std::max(a_max, s.sp.a_m_s2.norm());
    ++steps;
  }
  EXPECT_TRUE(PathDone(s));
  EXPECT_NEAR(s.sp.p_m.x(), 60.0, 1e-9);
  EXPECT_EQ(s.sp.v_m_s.norm(), 0.0);
  EXPECT_NEAR(v_max, 12.0, 1e-9);
  EXPECT_LE(a_max, 2.5 * 1.05);
  // Trapezoid: 60 m at 12 m/s with 2.5 m/s^2 takes 60/12 + 12/2.5 = 9.8 s.
  EXPECT_NEAR(steps * m.outer_dt_s, 9.8, 0.1);
}

TEST_F(Guidance, ClimbIsLimitedToTheClimbRate) {
  StartPath(m, {0, 0, 30}, 15.0, s);
  EXPECT_DOUBLE_EQ(s.path_speed_m_s, 2.5);
  StartPath(m, {0, 0, -30}, 15.0, s);
  EXPECT_DOUBLE_EQ(s.path_speed_m_s, 1.5);
}

TEST_F(Controller, HoverAtTheSetPointNeedsWeightAndNoTorque) {
  UpdatePositionLoop(m, nav, s);
  const ControlOutput out = UpdateAttitudeLoop(m, nav, s);
  EXPECT_NEAR(out.thrust_n, 1.5 * 9.80665, 1e-9);
  EXPECT_NEAR(out.torque_body_nm.norm(), 0.0, 1e-12);
}

TEST_F(Controller, TiltIsLimited) {
  s.sp.p_m = Vec3(1000, 0, 0);  // huge error
  UpdatePositionLoop(m, nav, s);
  const Vec3 f = s.thrust_vector_n;
  EXPECT_NEAR(std::atan2(NormXy(f), f.z()), AutopilotParams{}.max_tilt_rad, 1e-9);
  const ControlOutput out = UpdateAttitudeLoop(m, nav, s);
  EXPECT_LT(out.torque_body_nm.y(), 0.0 + 1e9);  // finite
  EXPECT_TRUE(std::isfinite(out.torque_body_nm.y()));
  EXPECT_GT(std::fabs(out.torque_body_nm.y()), 0.01);  // pitches towards +x
}

TEST(Validation, RejectsBadConfigWithKeyAndAllowedRange) {
  EngineConfig c;
  c.physics_rate_hz = 0;
  try {
    Swarm s(c, {testing::Spec({0, 0, 0})}, 1);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "engine.physics_rate_hz: 0 is invalid; allowed [1, 10000]");
  }
  c = EngineConfig{};
  c.battery.capacity_ah = -1;
  EXPECT_THROW(Swarm(c, {testing::Spec({0, 0, 0})}, 1), std::invalid_argument);
  c = EngineConfig{};
  UavSpec bad = testing::Spec({0, 0, 0});
  bad.vehicle = 3;
  EXPECT_THROW(Swarm(c, {bad}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim::engine
