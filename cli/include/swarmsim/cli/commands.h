// The subcommands of `swarmsim` (cli/src/main.cc parses the command line and calls
// one of them). Each returns the process exit code.
#pragma once

#include <string>

#include "swarmsim/cli/run_plan.h"

namespace swarmsim::cli {

/// `swarmsim run`: validates the scenario, plans the run (run_plan.h), writes the
/// resolved scenario and run.json, starts the participants, drives the lockstep
/// (run_loop.h) and writes the outputs. Returns 0 done, 1 the run failed, 2 invalid
/// scenario, 3 done but a condition of `options.fail_on` held (run_health.h), 130
/// interrupted (SIGINT or SIGTERM).
int RunScenario(const RunOptions& options);

/// `swarmsim sweep ...` and `swarmsim plot ...`: replaces this process with
/// `<python> -m swarmsim <argv[1:]>` (interpreter: $SWARMSIM_PYTHON, else the
/// source tree's .venv/bin/python). Returns 2 only if that cannot start.
int DelegateToPython(int argc, char** argv);

/// `swarmsim validate`: 0 if valid (prints a summary, or the resolved YAML if
/// `print_resolved`), 2 with the errors on stderr otherwise.
int ValidateScenario(const std::string& scenario_path, bool print_resolved);

}  // namespace swarmsim::cli
