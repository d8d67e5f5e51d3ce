// The declaration of the landing module's parameters.
#include "swarmsim/landing/landing_params.h"

namespace swarmsim::landing {

const EnumTable<Strategy>& StrategyNames() {
  static const EnumTable<Strategy> table{{Strategy::kGpsOnly, "gps"},
                                         {Strategy::kStatic, "static"},
                                         {Strategy::kAdaptive, "adaptive"}};
  return table;
}

const EnumTable<Start>& StartNames() {
  static const EnumTable<Start> table{{Start::kGround, "ground"}, {Start::kHandOver, "hand_over"}};
  return table;
}

const params::Table<LandingModuleParams>& LandingModuleTable() {
  using M = LandingModuleParams;
  using L = LandingParams;
  // Keys of Tables 8.1-8.2, flat among the module's keys.
  auto tables = [](auto member) {
    return [member](M& m) -> auto& { return m.landing.*member; };
  };
  static const auto table =
      params::Table<M>()
          .Choice("strategy", &M::strategy, StrategyNames(),
                  "gps: land on the pad's coordinates (baseline); static: Algorithm 8.1; adaptive: "
                  "Algorithm 8.2")
          .Choice("start", &M::start, StartNames(),
                  "ground: arm and climb to altitude_m; hand_over: the UAV comes in the air from "
                  "another module")
          .Integer("pad", &M::pad, -1, 1e6,
                   "pad (world.pads index) every UAV lands on; -1 = UAV i on pad i")
          .Number("altitude_m", &M::altitude_m, 1.0, 1000.0,
                  "approach altitude above the pad [m] (thesis: 20)")
          .Number("speed_mps", &M::speed_mps, 0.1, 15.0, "approach speed [m/s]")
          .Number("quad_decimate", &M::quad_decimate, 1.0, 4.0,
                  "AprilTag quad_decimate high up (2: 4x faster, reliable only below ~10 m)")
          .Number("low_quad_decimate", &M::low_quad_decimate, 1.0, 4.0,
                  "AprilTag quad_decimate below low_below_m")
          .Number("low_below_m", &M::low_below_m, 0.0, 1000.0,
                  "height above the pad where low_quad_decimate starts [m]")
          .Number("z1_m", tables(&L::z1_m), 0.05, 5.0,
                  "Table 8.1 z1: below it the flight controller lands [m]")
          .Number("z2_m", tables(&L::z2_m), 0.5, 100.0,
                  "Table 8.1 z2: above it alpha_high_deg applies [m]")
          .Number("alpha_high_deg", tables(&L::alpha_high_deg), 1.0, 60.0,
                  "Table 8.1: virtual border angle above z2 [deg]")
          .Number("alpha_low_deg", tables(&L::alpha_low_deg), 1.0, 60.0,
                  "Table 8.1: virtual border angle at or below z2 [deg]")
          .Number("v1", tables(&L::v1), 0.0, 1.0,
                  "Table 8.2: horizontal speed farther than 1 m [fraction of full scale]")
          .Number("v2", tables(&L::v2), 0.0, 1.0,
                  "Table 8.2: horizontal speed within 1 m [fraction]")
          .Number("v3", tables(&L::v3), 0.0, 1.0,
                  "Table 8.2: descent speed at or below 6 m [fraction]")
          .Duration("abort_after_s", tables(&L::abort_after_ns), params::TimeUnit::kSeconds, 1.0,
                    1e4, "no marker this long: GPS landing [s] (thesis: 30)")
          .Number("horizontal_full_scale_mps", tables(&L::horizontal_full_scale_m_s), 0.1, 30.0,
                  "speed of 100 % roll/pitch [m/s]")
          .Number("vertical_full_scale_mps", tables(&L::vertical_full_scale_m_s), 0.1, 10.0,
                  "speed of 100 % descent [m/s]")
          .Number("handover_below_m", tables(&L::handover_below_m), -1.0, 10.0,
                  "below this and within handover_radius_m the flight controller lands [m]; -1 "
                  "= auto: 0 if the pad's smallest marker fits the view at z1 (three_marker), "
                  "else 0.6")
          .Number("handover_radius_m", tables(&L::handover_radius_m), 0.0, 10.0,
                  "centred enough to hand over low down [m]")
          .Flag("trace_frames", &M::trace_frames,
                "log a landing_frame event per camera frame (for the figures)");
  return table;
}

}  // namespace swarmsim::landing
