// The scenario's `radio:` section: the channel model and its parameters.
#pragma once

#include <memory>

#include "swarmsim/core/schema.h"

namespace swarmsim::netsim {

/// The schema of `radio:`.
std::shared_ptr<const params::Schema> RadioSectionSchema();

}  // namespace swarmsim::netsim
