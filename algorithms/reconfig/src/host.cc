#include "swarmsim/reconfig/host.h"

#include "swarmsim/agent/module_host.h"
#include "swarmsim/reconfig/descriptor.h"
#include "swarmsim/reconfig/reconfig_agent.h"

namespace swarmsim::reconfig {

namespace {

// Adds the master's plan and stage times, and how many UAVs finished, to the module's metrics.
void Summarise(nlohmann::json& metrics) {
  int finished = 0;
  for (const auto& a : metrics["agents"]) {
    if (a.contains("plan")) {
      for (const char* key :
           {"plan", "stage_s", "targets_s", "total_s", "trigger_s", "command_sent_s"})
        metrics[key] = a[key];
    }
    finished += a["finished"].get<bool>();
  }
  metrics["uavs_finished"] = finished;
}

}  // namespace

std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context) {
  ReconfigAgentParams params = agent::BindModuleParams(ReconfigAgentTable(), context);
  params.plan.seed = context.scenario.seed();
  return agent::ModuleHostPerUav<ReconfigAgent>(context, Descriptor(), params, Summarise);
}

}  // namespace swarmsim::reconfig
