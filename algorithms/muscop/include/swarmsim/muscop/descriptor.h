// The `module: muscop` descriptor: its program, parameters, checks and bus commands
// (swarmsim/scenario/module_descriptor.h).
#pragma once

#include "swarmsim/scenario/module_descriptor.h"

namespace swarmsim::muscop {

/// The descriptor of `module: muscop`.
const scenario::ModuleDescriptor& Descriptor();

}  // namespace swarmsim::muscop
