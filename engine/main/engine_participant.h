// The engine as a co-simulation participant: applies the commands, faults and
// hand-overs of the previous step, advances the ODE swarm through the window,
// and publishes the swarm state (truth and estimate) and the physical events.
//
// Subscribes: COMMANDS, FAULTS, PHASE. Publishes: SWARM_STATE (at the window's end), EVENTS.
#pragma once

#include <memory>
#include <vector>

#include "swarmsim/cosim/participant.h"
#include "swarmsim/engine/swarm.h"

namespace swarmsim::engine {

/// One Swarm driven by the lockstep.
class EngineParticipant : public cosim::Model {
 public:
  /// `swarm` is owned.
  explicit EngineParticipant(std::unique_ptr<Swarm> swarm);

  std::vector<std::string> Subscriptions() const override;
  void Step(const cosim::Window& window, const cosim::Inputs& inputs, cosim::Outbox& out) override;
  /// Per-UAV energy, distance, collisions, near misses; swarm totals and minimum separation.
  nlohmann::json Metrics() const override;

 private:
  std::unique_ptr<Swarm> swarm_;
  std::int64_t bad_faults_ = 0;  // fault messages for unknown UAVs or kinds
};

}  // namespace swarmsim::engine
