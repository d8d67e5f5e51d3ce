// The scenario catalogue of swarmsim: every section and every module the programs
// know, assembled in the order a scenario file lists them. The command line
// validates scenarios against it; the Python package asks it (through swarmsim.core
// and `swarmsim schema --json`) which modules exist and which commands they take.
#pragma once

#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::cli {

/// The catalogue (built on first use; thread-safe thereafter).
const scenario::Catalogue& ScenarioCatalogue();

}  // namespace swarmsim::cli
