// Hosts the agents of one module, one per UAV, as a single co-simulation
// participant. It splits the swarm state (estimates only) and the receptions
// by UAV, steps the agents in id order, and batches what they do.
//
// Subscribes: SWARM_STATE, RADIO_RX, PHASE, SWARM_COMMAND (+ CAMERA for a camera host).
// Publishes: COMMANDS, RADIO_TX, EVENTS, PHASE (+ CAMERA_CONTROL).
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "swarmsim/agent/agent.h"
#include "swarmsim/cosim/participant.h"
#include "swarmsim/radio_rx_batch_t.hpp"
#include "swarmsim/swarm_state_t.hpp"

namespace swarmsim::agent {

/// `uav_count` agents of type A (agent i drives UAV i), each built as A(args...).
template <class A, class... Args>
std::vector<std::unique_ptr<Agent>> AgentsPerUav(int uav_count, const Args&... args) {
  std::vector<std::unique_ptr<Agent>> agents;
  agents.reserve(static_cast<std::size_t>(std::max(uav_count, 0)));
  for (int i = 0; i < uav_count; ++i) agents.push_back(std::make_unique<A>(args...));
  return agents;
}

/// A module's agents as a participant model.
class AgentHost : public cosim::Model {
 public:
  /// `module` is the module's name (the command owner); `agents[i]` drives UAV i;
  /// with `camera` the agents also get their UAV's camera frames. `bus_commands` are the
  /// SWARM_COMMAND commands the module takes; any other command to it is not passed on
  /// but logged as a `command_rejected` event.
  AgentHost(std::string module, std::vector<std::unique_ptr<Agent>> agents, bool camera = false,
            std::vector<std::string> bus_commands = {});

  std::vector<std::string> Subscriptions() const override;
  void Step(const cosim::Window& window, const cosim::Inputs& inputs, cosim::Outbox& out) override;
  bool Done() const override;
  /// {"agents": [per-agent metrics...]} plus what the summary adds (SummariseWith).
  nlohmann::json Metrics() const override;

  /// Why module `module` (a scenario name) cannot take bus command `command`; "" if it can.
  using CommandRefusal =
      std::function<std::string(const std::string& module, const std::string& command)>;
  /// Checks every command the agents send (Actions::SendCommand) with `refusal`; a refused
  /// command makes Step() throw std::invalid_argument("module_command: <refusal>").
  /// Null (the default): commands are sent unchecked.
  void CheckCommandsWith(CommandRefusal refusal) { refusal_ = std::move(refusal); }

  /// Adds module-wide figures (e.g. swarm totals) to `metrics`, which holds the
  /// per-agent metrics as {"agents": [...]}.
  using Summary = std::function<void(nlohmann::json& metrics)>;
  /// Metrics() ends with `summary`. Null (the default): the per-agent metrics only.
  void SummariseWith(Summary summary) { summary_ = std::move(summary); }

 private:
  std::string module_;
  std::vector<std::unique_ptr<Agent>> agents_;
  std::vector<OwnState> own_;
  bool camera_ = false;  // subscribes to CAMERA
  // Per-step scratch, kept so that a step allocates only when the traffic grows:
  // the decoded inputs and each UAV's share of them.
  swarm_state_t state_;
  std::vector<radio_rx_batch_t> rx_batches_;
  std::vector<std::vector<Received>> received_;
  std::vector<std::vector<HandOver>> handed_;
  std::vector<std::vector<camera_frame_t>> frames_;
  std::vector<std::string> bus_commands_;  // SWARM_COMMAND commands passed on to the agents
  CommandRefusal refusal_;                 // checks the commands the agents send; null: none
  Summary summary_;                        // adds the module-wide metrics; null: none
};

}  // namespace swarmsim::agent
