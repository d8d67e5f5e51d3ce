// `swarmsim run`: validates the scenario, starts the participants on a private
// LCM port, drives the lockstep, and writes the run's outputs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace swarmsim::cli {

/// Options of `swarmsim run`.
struct RunOptions {
  std::string scenario_path;           ///< scenario YAML
  std::string out_dir;                 ///< output folder ("" = runs/<scenario stem>)
  std::optional<std::uint64_t> seed;   ///< overrides the scenario's seed
  double realtime_factor = 0;          ///< >0: pace sim time to wall time x factor
  double bus_loss = 0;                 ///< testing: fraction of bus messages every process drops
  bool quiet = false;                  ///< no progress line, no summary
  std::string transport;               ///< overrides cosim.transport ("" = the scenario's)
  std::string cpu_affinity;            ///< overrides cosim.cpu_affinity ("" = the scenario's)
};

/// Runs one scenario. Returns the process exit code: 0 done, 1 the run failed,
/// 2 invalid scenario or options, 130 interrupted.
int RunScenario(const RunOptions& options);

/// `swarmsim sweep ...` and `swarmsim plot ...`: replaces this process with
/// `<python> -m swarmsim <argv[1:]>` (interpreter: $SWARMSIM_PYTHON, else the
/// source tree's .venv/bin/python). Returns 2 only if that cannot start.
int DelegateToPython(int argc, char** argv);

/// `swarmsim validate`: 0 if valid (prints a summary, or the resolved YAML if
/// `print_resolved`), 2 with the errors on stderr otherwise.
int ValidateScenario(const std::string& scenario_path, bool print_resolved);

}  // namespace swarmsim::cli
