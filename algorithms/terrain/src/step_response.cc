#include "swarmsim/terrain/step_response.h"

#include <algorithm>
#include <cmath>

#include "swarmsim/engine/swarm.h"

namespace swarmsim::terrain {

StepResponse RunStepResponse(const FollowParams& p, double step_m, double duration_s) {
  engine::EngineConfig config;
  config.sensors.gnss_sigma_horizontal_m = config.sensors.gnss_sigma_vertical_m = 0;
  config.sensors.baro_sigma_m = config.sensors.velocity_sigma_m_s = 0;
  config.autopilot.max_climb_rate_m_s = p.max_vertical_mps;
  config.autopilot.max_descent_rate_m_s = p.max_vertical_mps;
  engine::UavSpec spec;
  spec.owner = "terrain";
  engine::Swarm swarm(config, {spec}, 1);
  engine::Command c;
  c.type = engine::CommandType::kArm;
  swarm.ApplyCommand("terrain", 0, c);
  c.type = engine::CommandType::kTakeoff;
  c.altitude_m = 20;
  swarm.ApplyCommand("terrain", 0, c);
  const std::int64_t period = std::llround(p.period_s * 1e9);
  std::int64_t t = 0;
  while (t < 40'000'000'000) swarm.Step(t += period);  // climbed and settled at 20 m
  const double z0 = swarm.Estimate(0).position_m.z();
  FollowState state;
  StepResponse r;
  r.step_m = step_m;
  const int updates = static_cast<int>(std::llround(duration_s / p.period_s));
  double peak = 0;
  for (int k = 0; k < updates; ++k) {
    engine::Command v;
    v.type = engine::CommandType::kVelocity;
    v.velocity_m_s =
        Vec3(0, 0, VerticalSpeed(p, z0 + step_m - swarm.Estimate(0).position_m.z(), state));
    swarm.ApplyCommand("terrain", 0, v);
    swarm.Step(t += period);
    const double rise = swarm.Truth(0).position_m.z() - z0;
    r.rise_m.push_back(rise);
    peak = std::max(peak, rise);
    if (r.rise_s < 0 && rise >= 0.9 * step_m) r.rise_s = (k + 1) * p.period_s;
  }
  r.overshoot = std::max(0.0, peak / step_m - 1.0);
  r.final_m = r.rise_m.back();
  for (int k = updates - 1; k >= 0; --k) {
    if (std::fabs(r.rise_m[static_cast<std::size_t>(k)] - step_m) > 0.05 * step_m) {
      r.settle_s = k + 1 < updates ? (k + 2) * p.period_s : -1.0;
      break;
    }
    if (k == 0) r.settle_s = p.period_s;
  }
  return r;
}

}  // namespace swarmsim::terrain
