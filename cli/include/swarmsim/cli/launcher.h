// Supervision: starts the participant processes of a run, watches them, and
// stops them. Each child's stdin is /dev/null; its stdout and stderr go to its log
// file (<out>/logs/<name>.log in a run).
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace swarmsim::cli {

/// One process to start.
struct ChildSpec {
  std::string name;               ///< participant name
  std::string program;            ///< executable path
  std::vector<std::string> args;  ///< arguments after the program name
  std::string log_path;           ///< file receiving stdout and stderr
};

/// How a child ended.
struct ChildExit {
  std::string name;  ///< participant name
  std::string how;   ///< "exited with code 3", "was killed by signal 9 (Killed)"
};

/// The set of running participant processes.
class Launcher {
 public:
  Launcher() = default;
  Launcher(const Launcher&) = delete;
  Launcher& operator=(const Launcher&) = delete;
  /// Kills whatever still runs.
  ~Launcher();

  /// Starts `spec`. Throws std::runtime_error if the program cannot be started.
  void Spawn(const ChildSpec& spec);

  /// Collects children that ended since the last call; the first one, if any.
  std::optional<ChildExit> Reap();

  /// True once every child has ended (reaping them).
  bool AllExited();

  /// SIGKILL to child `name` if it still runs (no-op for "" or unknown names).
  void Kill(const std::string& name);

  /// SIGTERM to every child still running, then SIGKILL after `grace_ms`.
  void TerminateAll(int grace_ms);

  /// The last `lines` lines of the log of child `name`.
  std::string Tail(const std::string& name, int lines) const;

 private:
  struct Child {
    ChildSpec spec;
    pid_t pid = -1;
    bool running = false;
  };
  std::vector<Child> children_;
};

}  // namespace swarmsim::cli
