#include "swarmsim/takeoff/host.h"

#include "swarmsim/agent/module_host.h"
#include "swarmsim/takeoff/descriptor.h"
#include "swarmsim/takeoff/takeoff_agent.h"

namespace swarmsim::takeoff {

namespace {

// Adds the master's plan figures to the module's metrics.
void Summarise(nlohmann::json& metrics) {
  int in_slot = 0;
  for (const auto& a : metrics["agents"]) {
    if (a.contains("plan")) metrics["plan"] = a["plan"];
    in_slot += a["in_slot_s"].get<double>() >= 0;
  }
  metrics["uavs_in_slot"] = in_slot;
}

}  // namespace

std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context) {
  TakeoffAgentParams params = agent::BindModuleParams(TakeoffAgentTable(), context);
  params.air.seed = context.scenario.seed();
  return agent::ModuleHostPerUav<TakeoffAgent>(context, Descriptor(), params, Summarise);
}

}  // namespace swarmsim::takeoff
