// Parameters of the landing module (`modules[].params` of `module: landing`),
// declared once: the vision landing strategies' Tables 8.1 and 8.2 and eq. 8.1
// of the thesis (LandingParams) and the module's flight plan
// (LandingModuleParams). The thesis gives speeds as percentages of the RC stick
// range; swarmsim flies velocity set-points, so a percentage p means p * full
// scale. Light: core only (the command line's catalogue links it).
#pragma once

#include <cstdint>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/params.h"
#include "swarmsim/core/time.h"

namespace swarmsim::landing {

/// How a UAV lands once it is over the pad's surveyed coordinates.
enum class Strategy : std::uint8_t {
  kGpsOnly,   ///< the autopilot's `land` on the GNSS estimate (baseline)
  kStatic,    ///< Algorithm 8.1
  kAdaptive,  ///< Algorithm 8.2
};

/// Names of Strategy: "gps", "static", "adaptive".
const EnumTable<Strategy>& StrategyNames();

/// Where the module takes its UAVs from.
enum class Start : std::uint8_t {
  kGround,    ///< on the ground: arm and climb to the approach altitude
  kHandOver,  ///< in the air, handed over by another module
};

/// Names of Start: "ground", "hand_over".
const EnumTable<Start>& StartNames();

/// Algorithms 8.1 / 8.2 parameters; defaults are the thesis's values.
struct LandingParams {
  double z1_m = 0.30;            ///< Table 8.1: below it the flight controller lands [m]
  double z2_m = 13.0;            ///< Table 8.1: above it the wide virtual border applies [m]
  double alpha_high_deg = 20.0;  ///< Table 8.1: virtual border angle above z2 [deg]
  double alpha_low_deg = 10.0;   ///< Table 8.1: virtual border angle at or below z2 [deg]
  double v1 = 0.15;              ///< Table 8.2: horizontal speed farther than near_distance_m
  double v2 = 0.05;              ///< Table 8.2: horizontal speed when nearer
  double v3 = 0.10;              ///< Table 8.2: descent speed at or below fast_descent_above_m
  double near_distance_m = 1.0;  ///< Alg. 8.2: distance that switches v1 -> v2 [m]
  double fast_descent_above_m = 6.0;  ///< eq. 8.1: above it descent = min(60 %, altitude * 2 %) [m]
  double fast_descent_max = 0.60;     ///< eq. 8.1: 60 %
  double fast_descent_per_m = 0.02;   ///< eq. 8.1: 2 % per metre of altitude [1/m]
  double static_descent = 0.10;       ///< Alg. 8.1 experiments: throttle lowered by 10 %
  double static_horizontal = 0.05;    ///< Alg. 8.1 experiments: roll/pitch 5 %
  double recovery_climb_m = 1.0;      ///< Alg. 8.2: climb when the marker is lost [m]
  /// swarmsim: below this and within handover_radius_m the autopilot lands [m]; -1 = auto
  /// (AutoHandoverBelowM, resolved per pad by the module agent before the first frame).
  double handover_below_m = -1.0;
  double handover_radius_m = 0.06;   ///< swarmsim: centred enough to hand over (2x after a loss) [m]
  double horizontal_gain_1_s = 2.0;  ///< swarmsim: horizontal speed <= gain * distance [1/s]
  bool correct_while_descending = true;  ///< swarmsim: keep correcting horizontally in Descend
                                         ///< (false = the thesis's either/or)
  TimeNs abort_after_ns = 30 * kNsPerS;  ///< Alg. 8.1/8.2: no detection this long -> GPS landing
  /// Speed of 100 % roll/pitch [m/s] (swarmsim choice: v2 = 0.25 m/s beats GNSS drift).
  double horizontal_full_scale_m_s = 5.0;
  double vertical_full_scale_m_s = 1.5;  ///< speed of 100 % descent [m/s] (= engine descent limit)
};

/// The module's parameters: its flight plan, detector settings and Tables 8.1-8.2.
struct LandingModuleParams {
  Strategy strategy = Strategy::kAdaptive;  ///< how the UAVs land
  Start start = Start::kGround;             ///< where the UAVs come from
  int pad = -1;                             ///< pad every UAV lands on; -1 = UAV i on pad i
  double altitude_m = 20.0;                 ///< approach altitude above the pad [m]
  double speed_mps = 5.0;                   ///< approach speed [m/s]
  double quad_decimate = 1.0;               ///< AprilTag quad_decimate high up
  double low_quad_decimate = 2.0;           ///< AprilTag quad_decimate below low_below_m
  double low_below_m = 10.0;                ///< height above the pad below which it applies [m]
  LandingParams landing;                    ///< Tables 8.1-8.2 (and swarmsim's additions)
  bool trace_frames = false;                ///< log a `landing_frame` event per camera frame
};

/// The declaration of `modules[].params` of `module: landing`.
const params::Table<LandingModuleParams>& LandingModuleTable();

}  // namespace swarmsim::landing
