// The scenario catalogue of swarmsim: every section and every module the programs
// know, assembled in the order a scenario file lists them. The command line
// validates scenarios against it; the Python package asks it (through swarmsim.core
// and `swarmsim schema --json`) which modules exist and which commands they take.
#pragma once

#include <string>

#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::cli {

/// The catalogue (built on first use; thread-safe thereafter).
const scenario::Catalogue& ScenarioCatalogue();

/// Loads and validates the scenario file `path` with the `--set key.path=value` texts
/// `sets` applied (scenario/overrides.h) against ScenarioCatalogue() and prints its
/// warnings on stderr, one line each. Throws scenario::ScenarioError when invalid.
scenario::Scenario LoadScenario(const std::string& path, const std::vector<std::string>& sets = {});

}  // namespace swarmsim::cli
