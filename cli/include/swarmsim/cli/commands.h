// The subcommands of `swarmsim` (cli/src/main.cc parses the command line and calls
// one of them). Each returns the process exit code.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/cli/run_plan.h"

namespace swarmsim::cli {

/// `swarmsim run`: validates the scenario, plans the run (run_plan.h), writes the
/// resolved scenario and run.json, starts the participants, drives the lockstep
/// (run_loop.h) and writes the outputs. Returns 0 done, 1 the run failed, 2 invalid
/// scenario, 3 done but a condition of `options.fail_on` held (run_health.h), 4 an
/// output could not be written (e.g. a full disk), 130 interrupted (SIGINT or SIGTERM).
/// Refuses (1) an output folder that another run holds (run_lock.h).
int RunScenario(const RunOptions& options);

/// Options of `swarmsim check` (its command line).
struct CheckOptions {
  std::vector<std::string> scenarios;  ///< scenario files (empty: every one of the baseline file)
  std::string baseline_path;           ///< the baseline file (docs/check.md)
  bool record = false;                 ///< write the baseline file instead of checking
  std::optional<int> seeds;            ///< runs per scenario (default: as recorded, else 1)
  /// First seed of each scenario's runs (default: as recorded, else the scenario's seed).
  std::optional<std::uint64_t> seed_base;
  std::string junit_path;              ///< JUnit XML report to write ("" none)
  std::string out_dir = "runs/check";  ///< the runs' folders: <out_dir>/<scenario stem>/seed-<n>
};

/// `swarmsim check`: runs each scenario with each seed as `swarmsim run` does and
/// compares every metric of its run.json with the baseline file (docs/check.md),
/// printing one line per drifted metric; or, with `record`, writes the file. Returns 0
/// nothing drifted (or recorded), 1 a metric drifted or a run failed, 2 a usage or input
/// error (`file:line: key: problem` for a bad baseline file), 130 interrupted.
int CheckScenarios(const CheckOptions& options);

/// `swarmsim sweep ...` and `swarmsim plot ...`: replaces this process with
/// `<python> -m swarmsim <argv[1:]>` (interpreter: $SWARMSIM_PYTHON, else the
/// source tree's .venv/bin/python). Returns 2 only if that cannot start.
int DelegateToPython(int argc, char** argv);

/// `swarmsim validate`: 0 if valid (prints a summary, or the resolved YAML if
/// `print_resolved`), 2 with the errors on stderr otherwise.
int ValidateScenario(const std::string& scenario_path, bool print_resolved,
                     const std::vector<std::string>& sets = {});

}  // namespace swarmsim::cli
