// The heartbeat module's participant: one HeartbeatAgent per UAV in an AgentHost.
//
// Subscribes and publishes what agent::AgentHost does (no bus commands).
#pragma once

#include <memory>

#include "swarmsim/agent/agent_host.h"
#include "swarmsim/cosim/participant_main.h"

namespace swarmsim::heartbeat {

/// The host of module entry `context.module_index`: its params bound with
/// HeartbeatTable(), one agent per UAV; its metrics add the swarm's totals
/// (heartbeats_sent, heartbeats_received, delivery_ratio).
std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context);

}  // namespace swarmsim::heartbeat
