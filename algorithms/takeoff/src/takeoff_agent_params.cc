#include "swarmsim/takeoff/takeoff_agent_params.h"

#include "swarmsim/takeoff/batches.h"
#include "swarmsim/takeoff/conflicts.h"

namespace swarmsim::takeoff {

const params::Table<TakeoffAgentParams>& TakeoffAgentTable() {
  using P = TakeoffAgentParams;
  using params::TimeUnit;
  const auto air = params::Inside(&P::air);
  const auto plan = params::Inside(&P::plan);
  const auto detector = params::Inside(&P::plan, &TakeoffParams::detector);
  const auto path = params::Inside(&P::plan, &TakeoffParams::path);
  static const auto table =
      params::Table<P>()
          .Choice("air_shape", air(&formation::FormationParams::shape), formation::ShapeNames(),
                  "air formation (ArduSim's placement rules; docs/algorithms-planning.md)")
          .Number("air_spacing_m", air(&formation::FormationParams::min_distance_m), 1.0, 1e4,
                  "minimum distance between air slots [m]")
          .Integer("air_groups", &P::air_groups, 1, 1000,
                   "> 1: the centre slot alone and the other UAVs in this many groups of air_shape "
                   "around it (the split-up formation of thesis §6.3)")
          .Number("air_group_distance_m", &P::air_group_distance_m, 1.0, 1e5,
                  "air_groups > 1: distance from the centre slot to each group's first slot [m]")
          .Number("altitude_m", air(&formation::FormationParams::altitude_m), 1.0, 1e4,
                  "altitude of the air formation [m]")
          .Number("heading_deg", &P::heading_deg, -360.0, 360.0,
                  "formation axis, counter-clockwise from east [deg]")
          .Choice("assignment", &P::assignment, assignment::MethodNames(),
                  "which UAV takes which slot (thesis ch. 4)")
          .Choice("procedure", plan(&TakeoffParams::procedure), ProcedureNames(),
                  "take-off procedure (thesis 5.1)")
          .Choice("detector", detector(&DetectorParams::detector), DetectorNames(),
                  "conflict detection between flight paths (semi-simultaneous)")
          .Choice("batching", plan(&TakeoffParams::batching), BatchMethodNames(),
                  "grouping of conflict-free UAVs into batches")
          .Number("safety_m", detector(&DetectorParams::safety_m), 0.1, 1000.0,
                  "paths closer than this conflict [m] (thesis: 8 m)")
          .Number("granularity_m", detector(&DetectorParams::granularity_m), 0.01, 100.0,
                  "CSTH sampling step [m]")
          .Number("search_range_m", detector(&DetectorParams::search_range_m), 0.0, 1000.0,
                  "RSR altitude window [m]")
          .Number("sa1_height_m", path(&PathParams::sa1_height_m), 0.0, 1000.0,
                  "first vertical climb, above the ground position [m]")
          .Number("sa2_below_slot_m", path(&PathParams::sa2_below_slot_m), 0.0, 1000.0,
                  "end of the diagonal, below the slot [m]")
          .Number("speed_mps", &P::speed_mps, 0.1, 15.0,
                  "speed of the diagonal and final legs [m/s]")
          .Duration("beacon_period_ms", &P::beacon_period_ns, TimeUnit::kMillis, 10.0, 10000.0,
                    "repetition period of every take-off message [ms]")
          .Duration("discovery_timeout_s", &P::discovery_timeout_ns, TimeUnit::kSeconds, 0.1, 1e5,
                    "plan with the UAVs heard so far after this [s]")
          .Text("next_module", &P::next_module,
                "module the UAVs are handed to in their slots (\"\" = stay)");
  return table;
}

}  // namespace swarmsim::takeoff
