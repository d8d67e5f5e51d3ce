#include "swarmsim/takeoff/host.h"

#include "swarmsim/takeoff/descriptor.h"
#include "swarmsim/takeoff/takeoff_agent.h"

namespace swarmsim::takeoff {

namespace {

// Adds the master's plan figures to the module's metrics.
class TakeoffHost : public agent::AgentHost {
 public:
  using AgentHost::AgentHost;

 protected:
  void Summarise(nlohmann::json& metrics) const override {
    int in_slot = 0;
    for (const auto& a : metrics["agents"]) {
      if (a.contains("plan")) metrics["plan"] = a["plan"];
      in_slot += a["in_slot_s"].get<double>() >= 0;
    }
    metrics["uavs_in_slot"] = in_slot;
  }
};

}  // namespace

std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context) {
  TakeoffAgentParams params = TakeoffAgentTable().Bind(context.module_params());
  params.uav_count = context.scenario.uav_count();
  params.air.seed = context.scenario.seed();
  return std::make_unique<TakeoffHost>(
      context.options.name, agent::AgentsPerUav<TakeoffAgent>(params.uav_count, params), false,
      scenario::AcceptedCommands(Descriptor(), context.scenario.resolved, context.module_entry()));
}

}  // namespace swarmsim::takeoff
