// The take-off module's participant: one TakeoffAgent per UAV in an AgentHost.
//
// Subscribes and publishes what agent::AgentHost does (no bus commands).
#pragma once

#include <memory>

#include "swarmsim/agent/agent_host.h"
#include "swarmsim/cosim/participant_main.h"

namespace swarmsim::takeoff {

/// The host of module entry `context.module_index`: its params bound with
/// TakeoffAgentTable() (the random air formation seeded by the scenario), one agent per
/// UAV; its metrics add the master's plan (`plan`) and `uavs_in_slot`.
std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context);

}  // namespace swarmsim::takeoff
