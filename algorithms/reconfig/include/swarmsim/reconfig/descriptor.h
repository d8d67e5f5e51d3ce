// The `module: reconfig` descriptor: its program, parameters, checks and bus commands
// (swarmsim/scenario/module_descriptor.h).
#pragma once

#include "swarmsim/scenario/module_descriptor.h"

namespace swarmsim::reconfig {

/// The descriptor of `module: reconfig`.
const scenario::ModuleDescriptor& Descriptor();

}  // namespace swarmsim::reconfig
