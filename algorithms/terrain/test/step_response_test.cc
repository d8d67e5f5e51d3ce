#include "swarmsim/terrain/step_response.h"

#include <gtest/gtest.h>

#include <string>

namespace swarmsim::terrain {
namespace {

// Thesis Fig. 7.12: the tuned PD (Kp 1.5, Kd 1.9) on the engine's autopilot.
TEST(StepResponse, TunedPdSettlesWithLessThan20PercentOvershoot) {
  const StepResponse r = RunStepResponse(FollowParams{});
  RecordProperty("overshoot_percent", std::to_string(100 * r.overshoot));
  RecordProperty("rise_s", std::to_string(r.rise_s));
  RecordProperty("settle_s", std::to_string(r.settle_s));
  EXPECT_LT(r.overshoot, 0.20);
  EXPECT_NEAR(r.final_m, 10.0, 0.5);
  EXPECT_GT(r.rise_s, 0.0);
  EXPECT_LT(r.rise_s, 6.0);
  EXPECT_GT(r.settle_s, 0.0);
  EXPECT_LT(r.settle_s, 15.0);
}

// Thesis Fig. 7.11a (Kd 0): "at a value of 0.5 the UAV reaches the new altitude without
// any overshoot. However, the rise time is still too long"; a higher Kp rises faster.
TEST(StepResponse, LowProportionalGainRisesWithoutOvershootButSlowly) {
  FollowParams slow, fast;
  slow.kp = 0.5;
  slow.kd = fast.kd = 0.0;
  fast.kp = 1.5;
  const StepResponse s = RunStepResponse(slow), f = RunStepResponse(fast);
  EXPECT_LT(s.overshoot, 0.01);
  EXPECT_GT(s.rise_s, f.rise_s + 1.0);
}

// Thesis Fig. 7.11b (Kp 1.5): "if we increase the value of the K_d parameter, the
// overshoot will be reduced".
TEST(StepResponse, DerivativeGainReducesTheOvershoot) {
  FollowParams p;
  double previous = 1e9;
  for (double kd : {0.0, 0.5, 1.0}) {
    p.kd = kd;
    const double overshoot = RunStepResponse(p).overshoot;
    EXPECT_LT(overshoot, previous) << "kd " << kd;
    previous = overshoot;
  }
  p.kd = 0.0;
  EXPECT_GT(RunStepResponse(p).overshoot, 0.20);  // without damping the limit-free PD overshoots
}

// Kp 0: "the UAV will not change its altitude".
TEST(StepResponse, ZeroGainDoesNotMove) {
  FollowParams none;
  none.kp = 0.0;
  none.kd = 0.0;
  EXPECT_LT(std::abs(RunStepResponse(none).final_m), 0.2);
}

}  // namespace
}  // namespace swarmsim::terrain
