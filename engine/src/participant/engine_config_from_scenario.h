// Builds the engine's configuration from a resolved scenario (`engine:`,
// `world:`, `uavs:`, `faults:`, `modules:`).
#pragma once

#include <vector>

#include "swarmsim/engine/engine_config.h"
#include "swarmsim/scenario/scenario.h"

namespace swarmsim::engine {

/// Engine parameters of `scenario`. Throws std::runtime_error if a data file
/// (DEM, buildings) cannot be read.
EngineConfig EngineConfigFromScenario(const scenario::Scenario& scenario);

/// Every UAV's start (on the ground of `uavs:`, lifted to the terrain) and first owner
/// (the first module of `modules:`, or none).
std::vector<UavSpec> UavSpecsFromScenario(const scenario::Scenario& scenario);

}  // namespace swarmsim::engine
