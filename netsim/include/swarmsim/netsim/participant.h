// The radio channel on the bus: the co-simulation model that drives one Network
// through the lockstep, one window behind the others (swarmsim-netsim runs it in
// its own process; a test bed can run it in-process over the in-memory bus).
//
// Subscribes: RADIO_TX, SWARM_STATE, FAULTS. Publishes: RADIO_RX, EVENTS.
#pragma once

#include <memory>
#include <string>

#include "swarmsim/cosim/participant.h"
#include "swarmsim/scenario/scenario.h"

namespace swarmsim::netsim {

/// The channel model of resolved scenario `scenario` (radio:, world: buildings, faults:);
/// radio.csv is written to `radio_csv` after the final window ("" = not written).
/// Throws std::invalid_argument / std::runtime_error for invalid parameters or files.
std::unique_ptr<cosim::Model> MakeNetsimModel(const scenario::Scenario& scenario,
                                              const std::string& radio_csv);

}  // namespace swarmsim::netsim
