// The engine's random streams: RandomStream(seed, StreamComponent::kEngine,
// EnginePurpose::k..., uav) (swarmsim/core/random.h), one long-lived stream per
// UAV and purpose (counter 0).
#pragma once

#include <cstdint>

namespace swarmsim::engine {

/// What the engine draws for; the `purpose` of its stream keys (entity = UAV index).
enum class EnginePurpose : std::uint32_t {
  kGnss = 1,      ///< GNSS horizontal and vertical Gauss-Markov errors
  kBaro = 2,      ///< barometric altitude error
  kWind = 3,      ///< turbulence
  kVelocity = 4,  ///< velocity-estimate error
};

}  // namespace swarmsim::engine
