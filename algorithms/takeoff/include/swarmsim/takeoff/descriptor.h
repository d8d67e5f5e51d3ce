// The `module: takeoff` descriptor: its program, parameters, checks and bus commands
// (swarmsim/scenario/module_descriptor.h).
#pragma once

#include "swarmsim/scenario/module_descriptor.h"

namespace swarmsim::takeoff {

/// The descriptor of `module: takeoff`.
const scenario::ModuleDescriptor& Descriptor();

}  // namespace swarmsim::takeoff
