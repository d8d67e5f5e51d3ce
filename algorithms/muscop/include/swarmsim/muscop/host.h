// The MUSCOP module's participant: one MuscopAgent per UAV in an AgentHost.
//
// Subscribes and publishes what agent::AgentHost does; takes the bus command
// "reconfigure" when its reconfigure_module is a module of the scenario.
#pragma once

#include <memory>

#include "swarmsim/agent/agent_host.h"
#include "swarmsim/cosim/participant_main.h"

namespace swarmsim::muscop {

/// The host of module entry `context.module_index`: its params bound with MuscopTable(),
/// the mission made in the scenario's origin frame, the DEM of world.dem loaded for
/// terrain following, one agent per UAV; its metrics add the swarm's figures
/// (wait_s_mean, mission_time_s, uavs_landed, sub_swarms, messages, terrain).
std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context);

}  // namespace swarmsim::muscop
