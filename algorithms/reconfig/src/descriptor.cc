#include "swarmsim/reconfig/descriptor.h"

#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::reconfig {

namespace {

using params::Schema;

std::shared_ptr<Schema> ReconfigParams() {
  auto s = std::make_shared<Schema>();
  s->Enum("shape", "mesh", {"linear", "circle", "matrix", "mesh", "random"},
          "the new formation, centred on the swarm's centroid (docs/reconfig.md)")
      .Double("spacing_m", 10.0, 1.0, 1e4, "minimum distance between the new slots [m]")
      .Double("heading_deg", 0.0, -360.0, 360.0,
              "new formation axis, counter-clockwise from east [deg]")
      .Enum("approach", "D", {"A", "B", "C", "D"},
            "thesis 7.1.2: A random slots, B random + layers, C KMA, D KMA + layers")
      .Int("sectors", 3, 1, 1000, "direction sectors, one altitude layer each (Algorithm 7.1)")
      .Double("sector_offset_m", 5.0, 0.1, 1000.0, "altitude step between layers [m] (thesis: 5 m)")
      .Double("speed_mps", 5.0, 0.1, 30.0, "Move_XY speed [m/s]")
      .Double("vertical_speed_mps", 2.0, 0.1, 10.0,
              "Move_Z and Move_Z_Initial speed [m/s] (thesis: 2 m/s)")
      .Double("arrival_tolerance_m", 1.0, 0.05, 100.0,
              "own estimate this close to a stage target = reached [m]")
      .Double("collision_distance_m", 5.0, 0.1, 1000.0,
              "planned pairs closer than this are potential collisions [m]")
      .Double("beacon_period_ms", 200.0, 10.0, 10000.0, "repetition period of every message [ms]")
      .Double("trigger_time_s", 0.0, 0.0, 1e7,
              "the master starts the analysis no earlier than this [s]")
      .Enum(
          "trigger", "time", {"time", "command"},
          "time: at trigger_time_s; command: also not before a \"reconfigure\" command on the bus "
          "(from a module: python, docs/reconfig.md)")
      .String("next_module", "",
              "module the UAVs are handed to in their new slots (\"\" = land there)");
  return s;
}

std::string RefuseReconfigure(const YAML::Node& scenario, const YAML::Node& entry) {
  (void)scenario;
  return entry["params"]["trigger"].as<std::string>() == "command"
             ? ""
             : "its params.trigger is 'time': set trigger: command";
}

// A reconfiguration triggered by a bus command needs a module that can send one.
void Check(scenario::CheckContext& c, int i) {
  if (c.resolved()["modules"][i]["params"]["trigger"].as<std::string>() != "command") return;
  for (const YAML::Node& m : c.resolved()["modules"]) {
    const scenario::ModuleDescriptor* d = c.catalogue().Module(m["module"].as<std::string>());
    if (d != nullptr && d->sends_commands) return;
  }
  c.Error("modules[" + std::to_string(i) + "].params.trigger",
          "'command' needs a sender: add a module: python that calls act.module_command "
          "(docs/python.md)");
}

}  // namespace

const scenario::ModuleDescriptor& Descriptor() {
  static const scenario::ModuleDescriptor descriptor = [] {
    scenario::ModuleDescriptor d;
    d.name = "reconfig";
    d.doc = "The mid-air reconfiguration into a new formation (thesis §7.1, docs/reconfig.md).";
    d.program = "swarmsim-reconfig";
    d.params = ReconfigParams();
    d.commands.push_back(
        {"reconfigure", "plan the new formation now (params.trigger: command)", RefuseReconfigure});
    d.check = Check;
    return d;
  }();
  return descriptor;
}

}  // namespace swarmsim::reconfig
