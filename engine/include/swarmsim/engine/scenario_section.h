// The scenario's `engine:` section: physics, sensors, wind, battery, camera.
#pragma once

#include <memory>

#include "swarmsim/core/schema.h"

namespace swarmsim::engine {

/// The schema of `engine:`.
std::shared_ptr<const params::Schema> EngineSectionSchema();

}  // namespace swarmsim::engine
