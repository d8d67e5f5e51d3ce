// The `module: heartbeat` descriptor: its program, parameters, checks and bus commands
// (swarmsim/scenario/module_descriptor.h).
#pragma once

#include "swarmsim/scenario/module_descriptor.h"

namespace swarmsim::heartbeat {

/// The descriptor of `module: heartbeat`.
const scenario::ModuleDescriptor& Descriptor();

}  // namespace swarmsim::heartbeat
