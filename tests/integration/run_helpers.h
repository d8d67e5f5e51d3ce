// Helpers of the integration tests: start `swarmsim` as a user would, read its outputs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace swarmsim::testing {

/// What a finished `swarmsim` command left behind.
struct CommandResult {
  int exit_code = -1;  ///< process exit code
  std::string output;  ///< stdout and stderr, interleaved
  double wall_s = 0;   ///< how long it took [s]
};

/// The events of kind `kind` in run folder `out` (events.jsonl), in file order.
std::vector<nlohmann::json> Events(const std::string& out, const std::string& kind);

/// Runs shell `script` in a private network namespace (tests/netns-exec.sh); `$SWARMSIM`
/// in it is the swarmsim executable under test.
CommandResult Shell(const std::string& script);

/// Runs `swarmsim <args>` in a private network namespace.
CommandResult Swarmsim(const std::string& args);

/// Starts `swarmsim <args>` in the background; returns its pid. Output goes to `log`.
int SwarmsimInBackground(const std::string& args, const std::string& log);

/// Waits for background pid `pid`; returns its exit code.
int Wait(int pid);

/// A fresh, empty folder under the build tree for one test's outputs.
std::string FreshDir(const std::string& name);

/// The whole content of a file ("" if missing).
std::string ReadFile(const std::string& path);

/// Path of a scenario under tests/scenarios/.
std::string TestScenario(const std::string& file);

/// Pid of the participant `program` of the run writing to `out_dir`, waiting up to 10 s.
int ParticipantPid(const std::string& program, const std::string& out_dir);

}  // namespace swarmsim::testing
