#include "swarmsim/reconfig/descriptor.h"

#include "swarmsim/reconfig/reconfig_agent_params.h"
#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::reconfig {

namespace {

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
  using scenario::MetricKind;
  static const scenario::ModuleDescriptor descriptor{
      .name = "reconfig",
      .doc = "The mid-air reconfiguration into a new formation (thesis §7.1, docs/reconfig.md).",
      .program = "swarmsim-reconfig",
      .params = ReconfigAgentTable().schema(),
      .commands = {{"reconfigure", "plan the new formation now (params.trigger: command)",
                    RefuseReconfigure}},
      .metrics =
          {{"uavs_finished", MetricKind::kCount, "UAVs that flew every stage"},
           {"plan.uavs", MetricKind::kCount, "UAVs in the master's plan"},
           {"plan.sectors", MetricKind::kValue, "each UAV's direction sector, in id order"},
           {"plan.planned_potential_collisions", MetricKind::kCount,
            "planned pairs closer than collision_distance_m"},
           {"plan.planned_min_distance_xy_m", MetricKind::kValue,
            "planned minimum distance during Move_XY [m]"},
           {"plan.centre_m", MetricKind::kValue, "centre of the new formation, ENU [m]"},
           {"stage_s", MetricKind::kTime,
            "per stage: from the master's Stage message to every acknowledgement [s]"},
           {"targets_s", MetricKind::kTime, "from the plan to every TargetAck [s] (-1: not yet)"},
           {"total_s", MetricKind::kTime,
            "from the trigger to the last stage done [s] (-1: not yet)"},
           {"trigger_s", MetricKind::kTime, "when the master started the analysis [s] (-1: never)"},
           {"command_sent_s", MetricKind::kTime,
            "when the \"reconfigure\" command was sent [s] (-1: none)"},
           {"agents[].uav", MetricKind::kCount, "UAV id"},
           {"agents[].phase", MetricKind::kValue, "the agent's last protocol phase"},
           {"agents[].master", MetricKind::kCount, "its master"},
           {"agents[].target_m", MetricKind::kValue, "its new slot, ENU x, y [m]"},
           {"agents[].dz_m", MetricKind::kValue, "its Move_XY layer above the start altitude [m]"},
           {"agents[].own_stage_s", MetricKind::kTime, "its own move time per stage [s]"},
           {"agents[].finished", MetricKind::kValue, "true once it flew every stage"},
           {"agents[].sent", MetricKind::kCount, "messages it broadcast, by type"},
           {"agents[].received", MetricKind::kCount, "messages it received, by type"}},
      .check = Check,
  };
  return descriptor;
}

}  // namespace swarmsim::reconfig
