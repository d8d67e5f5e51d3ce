// The `module: python` descriptor: a module written in Python, run by
// `python -m swarmsim.module SCRIPT` with the interpreter that has the swarmsim
// package (docs/python.md).
#pragma once

#include "swarmsim/scenario/module_descriptor.h"

namespace swarmsim::cli {

/// The descriptor of `module: python`.
const scenario::ModuleDescriptor& PythonModuleDescriptor();

/// The interpreter for Python modules: SWARMSIM_PYTHON as `env` gives it (null `env`:
/// unset), else the source tree's .venv found from the programs' folder `bin_dir`.
/// Throws std::runtime_error saying how to get one when there is none.
std::string PythonInterpreter(const std::string& bin_dir, const scenario::EnvLookup& env);

}  // namespace swarmsim::cli
