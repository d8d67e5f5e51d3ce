#include "swarmsim/takeoff/descriptor.h"

#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::takeoff {

namespace {

using params::Schema;

std::shared_ptr<Schema> TakeoffParams() {
  auto s = std::make_shared<Schema>();
  s->Enum("air_shape", "matrix", {"linear", "circle", "matrix", "mesh", "random"},
          "air formation (ArduSim's placement rules; docs/algorithms-planning.md)")
      .Double("air_spacing_m", 20.0, 1.0, 1e4, "minimum distance between air slots [m]")
      .Int("air_groups", 1, 1, 1000,
           "> 1: the centre slot alone and the other UAVs in this many groups of air_shape around "
           "it "
           "(the split-up formation of thesis §6.3)")
      .Double("air_group_distance_m", 100.0, 1.0, 1e5,
              "air_groups > 1: distance from the centre slot to each group's first slot [m]")
      .Double("altitude_m", 30.0, 1.0, 1e4, "altitude of the air formation [m]")
      .Double("heading_deg", 0.0, -360.0, 360.0,
              "formation axis, counter-clockwise from east [deg]")
      .Enum("assignment", "kuhn_munkres", {"brute_force", "heuristic", "kuhn_munkres", "random"},
            "which UAV takes which slot (thesis ch. 4)")
      .Enum("procedure", "semi_simultaneous",
            {"sequential", "fast_sequential", "semi_simultaneous"},
            "take-off procedure (thesis 5.1)")
      .Enum("detector", "ed_cst", {"csth", "csth_rsr", "csth_dtd", "csth_rsr_dtd", "ed_cst"},
            "conflict detection between flight paths (semi-simultaneous)")
      .Enum("batching", "best", {"recursive", "dsatur", "best"},
            "grouping of conflict-free UAVs into batches")
      .Double("safety_m", 8.0, 0.1, 1000.0, "paths closer than this conflict [m] (thesis: 8 m)")
      .Double("granularity_m", 2.0, 0.01, 100.0, "CSTH sampling step [m]")
      .Double("search_range_m", 8.0, 0.0, 1000.0, "RSR altitude window [m]")
      .Double("sa1_height_m", 10.0, 0.0, 1000.0,
              "first vertical climb, above the ground position [m]")
      .Double("sa2_below_slot_m", 10.0, 0.0, 1000.0, "end of the diagonal, below the slot [m]")
      .Double("speed_mps", 5.0, 0.1, 15.0, "speed of the diagonal and final legs [m/s]")
      .Double("beacon_period_ms", 200.0, 10.0, 10000.0,
              "repetition period of every take-off message [ms]")
      .Double("discovery_timeout_s", 20.0, 0.1, 1e5,
              "plan with the UAVs heard so far after this [s]")
      .String("next_module", "", "module the UAVs are handed to in their slots (\"\" = stay)");
  return s;
}

}  // namespace

const scenario::ModuleDescriptor& Descriptor() {
  static const scenario::ModuleDescriptor descriptor = [] {
    scenario::ModuleDescriptor d;
    d.name = "takeoff";
    d.doc = "The distributed take-off into a formation (thesis ch. 5, docs/takeoff.md).";
    d.program = "swarmsim-takeoff";
    d.params = TakeoffParams();
    return d;
  }();
  return descriptor;
}

}  // namespace swarmsim::takeoff
