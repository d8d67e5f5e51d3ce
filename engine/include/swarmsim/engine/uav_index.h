// The index of a UAV in the engine's swarm.
#pragma once

#include <cstdint>

namespace swarmsim::engine {

/// Index of a UAV in the swarm, 0 .. Size()-1 (the scenario's UAV id).
using UavIndex = std::int32_t;

}  // namespace swarmsim::engine
