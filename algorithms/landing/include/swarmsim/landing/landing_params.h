// Parameters of the vision landing strategies (thesis Tables 8.1 and 8.2,
// eq. 8.1). The thesis gives speeds as percentages of the RC stick range;
// swarmsim flies velocity set-points, so a percentage p means p * full scale.
#pragma once

namespace swarmsim::landing {

// Algorithms 8.1 / 8.2 parameters; defaults are the thesis's values.
struct LandingParams {
  double z1_m = 0.30;            // Table 8.1: below it the flight controller lands
  double z2_m = 13.0;            // Table 8.1: above it the wide virtual border applies
  double alpha_high_deg = 20.0;  // Table 8.1: virtual border angle above z2
  double alpha_low_deg = 10.0;   // Table 8.1: virtual border angle at or below z2
  double v1 = 0.15;              // Table 8.2: horizontal speed when farther than near_distance_m
  double v2 = 0.05;              // Table 8.2: horizontal speed when nearer
  double v3 = 0.10;              // Table 8.2: descent speed at or below fast_descent_above_m
  double near_distance_m = 1.0;  // Alg. 8.2: distance that switches v1 -> v2, m
  double fast_descent_above_m = 6.0;  // eq. 8.1: above it descent = min(60 %, altitude * 2 %)
  double fast_descent_max = 0.60;     // eq. 8.1: 60 %
  double fast_descent_per_m = 0.02;   // eq. 8.1: 2 % per metre of altitude
  double static_descent = 0.10;       // Alg. 8.1 experiments: throttle lowered by 10 %
  double static_horizontal = 0.05;    // Alg. 8.1 experiments: roll/pitch 5 %
  double recovery_climb_m = 1.0;      // Alg. 8.2: climb when the marker is lost, m
  double handover_below_m = 0.6;     // swarmsim: below this and within handover_radius_m -> land, m
  double handover_radius_m = 0.06;   // swarmsim: centred enough to hand over (2x after a loss), m
  double horizontal_gain_1_s = 2.0;  // swarmsim: horizontal speed <= gain * distance, 1/s
  bool correct_while_descending =
      true;                     // swarmsim: horizontal correction during Descend (false = thesis)
  double abort_after_s = 30.0;  // Alg. 8.1/8.2: no detection this long -> GPS landing, s
  double horizontal_full_scale_m_s =
      5.0;  // speed of 100 % roll/pitch, m/s (swarmsim choice: v2 = 0.25 m/s beats GNSS drift)
  double vertical_full_scale_m_s = 1.5;  // speed of 100 % descent, m/s (= engine descent limit)
};

}  // namespace swarmsim::landing
