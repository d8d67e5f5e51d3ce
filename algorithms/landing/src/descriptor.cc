#include "swarmsim/landing/descriptor.h"

#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::landing {

namespace {

using params::Schema;

// Mirrors landing::LandingParams (Tables 8.1-8.2) and the module's flight plan.
std::shared_ptr<Schema> LandingParams() {
  auto s = std::make_shared<Schema>();
  s->Enum("strategy", "adaptive", {"gps", "static", "adaptive"},
          "gps: land on the pad's coordinates (baseline); static: Algorithm 8.1; adaptive: "
          "Algorithm 8.2")
      .Enum("start", "ground", {"ground", "hand_over"},
            "ground: arm and climb to altitude_m; hand_over: the UAV comes in the air from another "
            "module")
      .Int("pad", -1, -1, 1e6, "pad (world.pads index) every UAV lands on; -1 = UAV i on pad i")
      .Double("altitude_m", 20.0, 1.0, 1000.0, "approach altitude above the pad [m] (thesis: 20)")
      .Double("speed_mps", 5.0, 0.1, 15.0, "approach speed [m/s]")
      .Double("quad_decimate", 1.0, 1.0, 4.0,
              "AprilTag quad_decimate high up (2: 4x faster, reliable only below ~10 m)")
      .Double("low_quad_decimate", 2.0, 1.0, 4.0, "AprilTag quad_decimate below low_below_m")
      .Double("low_below_m", 10.0, 0.0, 1000.0,
              "height above the pad where low_quad_decimate starts [m]")
      .Double("z1_m", 0.30, 0.05, 5.0, "Table 8.1 z1: below it the flight controller lands [m]")
      .Double("z2_m", 13.0, 0.5, 100.0, "Table 8.1 z2: above it alpha_high_deg applies [m]")
      .Double("alpha_high_deg", 20.0, 1.0, 60.0, "Table 8.1: virtual border angle above z2 [deg]")
      .Double("alpha_low_deg", 10.0, 1.0, 60.0,
              "Table 8.1: virtual border angle at or below z2 [deg]")
      .Double("v1", 0.15, 0.0, 1.0,
              "Table 8.2: horizontal speed farther than 1 m [fraction of full scale]")
      .Double("v2", 0.05, 0.0, 1.0, "Table 8.2: horizontal speed within 1 m [fraction]")
      .Double("v3", 0.10, 0.0, 1.0, "Table 8.2: descent speed at or below 6 m [fraction]")
      .Double("abort_after_s", 30.0, 1.0, 1e4, "no marker this long: GPS landing [s] (thesis: 30)")
      .Double("horizontal_full_scale_mps", 5.0, 0.1, 30.0, "speed of 100 % roll/pitch [m/s]")
      .Double("vertical_full_scale_mps", 1.5, 0.1, 10.0, "speed of 100 % descent [m/s]")
      .Double("handover_below_m", -1.0, -1.0, 10.0,
              "below this and within handover_radius_m the flight controller lands [m]; -1 = auto: "
              "0 if the pad's smallest marker fits the view at z1 (three_marker), else 0.6")
      .Double("handover_radius_m", 0.06, 0.0, 10.0, "centred enough to hand over low down [m]")
      .Bool("trace_frames", false, "log a landing_frame event per camera frame (for the figures)");
  return s;
}

}  // namespace

const scenario::ModuleDescriptor& Descriptor() {
  static const scenario::ModuleDescriptor descriptor = [] {
    scenario::ModuleDescriptor d;
    d.name = "landing";
    d.doc =
        "Vision landing on AprilTag pads with the downward camera (thesis ch. 8, docs/landing.md).";
    d.program = "swarmsim-landing";
    d.params = LandingParams();
    return d;
  }();
  return descriptor;
}

}  // namespace swarmsim::landing
