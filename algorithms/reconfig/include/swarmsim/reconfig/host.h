// The reconfiguration module's participant: one ReconfigAgent per UAV in an AgentHost.
//
// Subscribes and publishes what agent::AgentHost does; takes the bus command
// "reconfigure" with params.trigger: command.
#pragma once

#include <memory>

#include "swarmsim/agent/agent_host.h"
#include "swarmsim/cosim/participant_main.h"

namespace swarmsim::reconfig {

/// The host of module entry `context.module_index`: its params bound with
/// ReconfigAgentTable() (the random approaches seeded by the scenario), one agent per
/// UAV; its metrics add the master's plan and stage times and `uavs_finished`.
std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context);

}  // namespace swarmsim::reconfig
