// The engine on the bus: the co-simulation model that drives one Swarm through
// the lockstep (swarmsim-engine runs it in its own process; a test bed can run it
// in-process over the in-memory bus).
//
// Subscribes: COMMANDS, FAULTS, PHASE (+ CAMERA_CONTROL with cameras).
// Publishes: SWARM_STATE (at each window's end), EVENTS (+ CAMERA).
#pragma once

#include <memory>

#include "swarmsim/cosim/participant.h"
#include "swarmsim/scenario/scenario.h"

namespace swarmsim::engine {

/// The engine model of resolved scenario `scenario` (engine:, world:, uavs:, faults:).
/// Throws std::invalid_argument / std::runtime_error for invalid parameters or files.
std::unique_ptr<cosim::Model> MakeEngineModel(const scenario::Scenario& scenario);

}  // namespace swarmsim::engine
