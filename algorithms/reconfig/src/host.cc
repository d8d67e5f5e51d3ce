#include "swarmsim/reconfig/host.h"

#include "swarmsim/reconfig/descriptor.h"
#include "swarmsim/reconfig/reconfig_agent.h"

namespace swarmsim::reconfig {

namespace {

// Adds the master's plan and stage times, and how many UAVs finished, to the module's metrics.
class ReconfigHost : public agent::AgentHost {
 public:
  using AgentHost::AgentHost;

 protected:
  void Summarise(nlohmann::json& metrics) const override {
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
};

}  // namespace

std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context) {
  ReconfigAgentParams params = ReconfigAgentTable().Bind(context.module_params());
  params.uav_count = context.scenario.uav_count();
  params.plan.seed = context.scenario.seed();
  return std::make_unique<ReconfigHost>(
      context.options.name, agent::AgentsPerUav<ReconfigAgent>(params.uav_count, params), false,
      scenario::AcceptedCommands(Descriptor(), context.scenario.resolved, context.module_entry()));
}

}  // namespace swarmsim::reconfig
