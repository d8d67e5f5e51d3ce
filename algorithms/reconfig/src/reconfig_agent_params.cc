#include "swarmsim/reconfig/reconfig_agent_params.h"

namespace swarmsim::reconfig {

const EnumTable<Trigger>& TriggerNames() {
  static const EnumTable<Trigger> table{{Trigger::kTime, "time"}, {Trigger::kCommand, "command"}};
  return table;
}

const params::Table<ReconfigAgentParams>& ReconfigAgentTable() {
  using P = ReconfigAgentParams;
  using params::TimeUnit;
  const auto plan = params::Inside(&P::plan);
  static const auto table =
      params::Table<P>()
          .Choice("shape", &P::shape, formation::ShapeNames(),
                  "the new formation, centred on the swarm's centroid (docs/reconfig.md)")
          .Number("spacing_m", &P::spacing_m, 1.0, 1e4,
                  "minimum distance between the new slots [m]")
          .Number("heading_deg", &P::heading_deg, -360.0, 360.0,
                  "new formation axis, counter-clockwise from east [deg]")
          .Choice("approach", plan(&ReconfigParams::approach), ApproachNames(),
                  "thesis 7.1.2: A random slots, B random + layers, C KMA, D KMA + layers")
          .Integer("sectors", plan(&ReconfigParams::sectors), 1, 1000,
                   "direction sectors, one altitude layer each (Algorithm 7.1)")
          .Number("sector_offset_m", plan(&ReconfigParams::sector_offset_m), 0.1, 1000.0,
                  "altitude step between layers [m] (thesis: 5 m)")
          .Number("speed_mps", &P::speed_mps, 0.1, 30.0, "Move_XY speed [m/s]")
          .Number("vertical_speed_mps", &P::vertical_speed_mps, 0.1, 10.0,
                  "Move_Z and Move_Z_Initial speed [m/s] (thesis: 2 m/s)")
          .Number("arrival_tolerance_m", &P::arrival_tolerance_m, 0.05, 100.0,
                  "own estimate this close to a stage target = reached [m]")
          .Number("collision_distance_m", &P::collision_distance_m, 0.1, 1000.0,
                  "planned pairs closer than this are potential collisions [m]")
          .Duration("beacon_period_ms", &P::beacon_period_ns, TimeUnit::kMillis, 10.0, 10000.0,
                    "repetition period of every message [ms]")
          .Duration("trigger_time_s", &P::trigger_ns, TimeUnit::kSeconds, 0.0, 1e7,
                    "the master starts the analysis no earlier than this [s]")
          .Choice("trigger", &P::trigger, TriggerNames(),
                  "time: at trigger_time_s; command: also not before a \"reconfigure\" command on "
                  "the bus (from a module: python, docs/reconfig.md)")
          .Text("next_module", &P::next_module,
                "module the UAVs are handed to in their new slots (\"\" = land there)");
  return table;
}

}  // namespace swarmsim::reconfig
