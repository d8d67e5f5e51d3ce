// The thesis's tuning experiment (§7.3.1, Figs. 7.10-7.12) on the real engine: a UAV
// holds its altitude, the reference steps up, and the PD (eq. 7.6) drives the
// autopilot's velocity mode every T_s on the UAV's own estimate.
#pragma once

#include <vector>

#include "swarmsim/terrain/follower.h"

namespace swarmsim::terrain {

// One step response.
struct StepResponse {
  double step_m = 0;           // size of the reference step [m]
  double overshoot = 0;        // (peak - step) / step, >= 0 [-]
  double rise_s = -1;          // first time the UAV is within 10 % of the step [s]; -1 = never
  double settle_s = -1;        // time after which it stays within 5 % [s]; -1 = never
  double final_m = 0;          // rise at the end [m]
  std::vector<double> rise_m;  // true rise above the start every T_s from the step on [m]
};

// Hovers one UAV (ideal sensors, no wind, climb and descent limits = the follower's
// max_v_ver) at 20 m, then steps the reference by `step_m` for `duration_s`.
StepResponse RunStepResponse(const FollowParams& params, double step_m = 10.0,
                             double duration_s = 30.0);

}  // namespace swarmsim::terrain
