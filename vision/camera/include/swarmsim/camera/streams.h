// The camera's random streams: RandomStream(seed, StreamComponent::kVision,
// VisionPurpose::k..., entity) (swarmsim/core/random.h).
#pragma once

#include <cstdint>

namespace swarmsim::camera {

/// What the vision component draws for; the `purpose` of its stream keys.
enum class VisionPurpose : std::uint32_t {
  kCameraNoise = 1,    ///< per UAV (entity = UAV id): exposure random walk and read noise
  kGroundTexture = 2,  ///< entity 0: the one ground texture every camera sees
};

}  // namespace swarmsim::camera
