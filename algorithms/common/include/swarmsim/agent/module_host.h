// What every module's MakeHost does (docs/development.md, "Adding a module"):
// bind the module entry's params with the module's table, then host the agents
// under the entry's name, with the bus commands the module's descriptor lets the
// entry take and the module's summary of the agents' metrics.
//
//   std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context) {
//     const HeartbeatParams params = agent::BindModuleParams(HeartbeatTable(), context);
//     return agent::ModuleHostPerUav<HeartbeatAgent>(context, Descriptor(), params, Summarise);
//   }
#pragma once

#include <memory>
#include <vector>

#include "swarmsim/agent/agent_host.h"
#include "swarmsim/core/params.h"
#include "swarmsim/cosim/participant_main.h"
#include "swarmsim/scenario/module_descriptor.h"

namespace swarmsim::agent {

/// The `params:` of the module entry of `context` bound with `table`, and `uav_count`
/// (a member of P that the table leaves out) set to the scenario's swarm size.
template <class P>
P BindModuleParams(const params::Table<P>& table, const cosim::ParticipantContext& context) {
  P params = table.Bind(context.module_params());
  params.uav_count = context.scenario.uav_count();
  return params;
}

/// The host of the module entry of `context`: named after the entry, with `agents`
/// (agents[i] drives UAV i), taking the bus commands of `descriptor` that the entry
/// accepts as configured (scenario::AcceptedCommands), its metrics completed by
/// `summary` (null: none); with `camera` the agents get their UAV's camera frames.
std::unique_ptr<AgentHost> ModuleHost(const cosim::ParticipantContext& context,
                                      const scenario::ModuleDescriptor& descriptor,
                                      std::vector<std::unique_ptr<Agent>> agents,
                                      AgentHost::Summary summary = {}, bool camera = false);

/// ModuleHost with `params.uav_count` agents A(params), one per UAV.
template <class A, class P>
std::unique_ptr<AgentHost> ModuleHostPerUav(const cosim::ParticipantContext& context,
                                            const scenario::ModuleDescriptor& descriptor,
                                            const P& params, AgentHost::Summary summary = {}) {
  return ModuleHost(context, descriptor, AgentsPerUav<A>(params.uav_count, params),
                    std::move(summary));
}

}  // namespace swarmsim::agent
