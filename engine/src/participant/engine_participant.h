// The engine as a co-simulation participant: applies the commands, faults and
// hand-overs of the previous step, advances the ODE swarm through the window,
// and publishes the swarm state (truth and estimate) and the physical events.
//
// With cameras it also renders the frames due inside the window (stepping the
// swarm to each frame time) and publishes them on CAMERA.
//
// Subscribes: COMMANDS, FAULTS, PHASE (+ CAMERA_CONTROL with cameras).
// Publishes: SWARM_STATE (at the window's end), EVENTS (+ CAMERA).
#pragma once

#include <memory>
#include <vector>

#include "camera_publisher.h"
#include "swarmsim/cosim/participant.h"
#include "swarmsim/engine/swarm.h"
#include "swarmsim/fiducial/pad.h"

namespace swarmsim::engine {

/// One Swarm driven by the lockstep.
class EngineParticipant : public cosim::Model {
 public:
  /// `swarm` and `cameras` (null = no cameras) are owned; `pads` are the landing
  /// pads the landing errors are measured against (world.pads).
  EngineParticipant(std::unique_ptr<Swarm> swarm,
                    std::unique_ptr<CameraPublisher> cameras = nullptr,
                    std::vector<fiducial::PadSpec> pads = {});

  std::vector<std::string> Subscriptions() const override;
  void Step(const cosim::Window& window, const cosim::Inputs& inputs, cosim::Outbox& out) override;
  /// Per-UAV energy and distance; swarm totals (collisions, UAV-UAV collision pairs, crashes,
  /// near-miss pairs, failed UAVs, UAVs in the air at the end and those of them landing) and
  /// the minimum separation;
  /// with pads, "landing": each flown UAV's truth horizontal distance to the nearest pad's
  /// landing point once landed (null while not), that pad, and whether it rests on its board.
  nlohmann::json Metrics() const override;

 private:
  // The "landing" metrics (see Metrics()).
  nlohmann::json LandingErrors() const;

  std::unique_ptr<Swarm> swarm_;
  std::unique_ptr<CameraPublisher> cameras_;  // null: no cameras
  std::vector<fiducial::PadSpec> pads_;       // landing pads (truth)
  std::vector<bool> flown_;                   // per UAV: has been in the air
  std::int64_t bad_faults_ = 0;               // fault messages for unknown UAVs or kinds
};

}  // namespace swarmsim::engine
