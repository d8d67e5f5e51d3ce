// The landing module's participant: one LandingModuleAgent per UAV in an AgentHost
// with the camera (agents get their own UAV's frames and switch its camera).
//
// Subscribes and publishes what agent::AgentHost does (no bus commands).
#pragma once

#include <memory>

#include "swarmsim/agent/agent_host.h"
#include "swarmsim/cosim/participant_main.h"

namespace swarmsim::landing {

/// The host of module entry `context.module_index`: its params bound with
/// LandingModuleTable(), the surveyed pads of `world.pads` and the camera of
/// `engine.camera`; UAV i lands on pad `params.pad`, or on pad i when it is -1 (the
/// descriptor's check guarantees the pad exists). Its metrics add the swarm's
/// uavs_landed, aborts, longest_gap_frames and mean_landing_time_s.
std::unique_ptr<agent::AgentHost> MakeHost(const cosim::ParticipantContext& context);

}  // namespace swarmsim::landing
