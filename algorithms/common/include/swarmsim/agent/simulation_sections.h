// The sections of a scenario that every run of agents needs, whatever its modules:
// the run keys, the lockstep, the origin, the swarm on the ground, the world, the
// engine, the radio and the faults, with their cross-checks and resolvers. The
// command line's catalogue and the in-process test bed (test_bed.h) are both
// built on it; each adds its modules (and the command line its `outputs:`).
#pragma once

#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::agent {

/// Adds to `catalogue` the top-level run keys and the sections `cosim`, `origin`,
/// `uavs` (with the resolver of the ground positions), `world`, `engine`, `radio` and
/// the list `faults` (with its check), in this order.
void AddSimulationSections(scenario::Catalogue& catalogue);

}  // namespace swarmsim::agent
