// The `module: landing` descriptor: its program, parameters, checks and bus commands
// (swarmsim/scenario/module_descriptor.h).
#pragma once

#include "swarmsim/scenario/module_descriptor.h"

namespace swarmsim::landing {

/// The descriptor of `module: landing`.
const scenario::ModuleDescriptor& Descriptor();

}  // namespace swarmsim::landing
