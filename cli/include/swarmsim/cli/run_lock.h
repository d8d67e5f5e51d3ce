// The lock a run holds on its output folder: an exclusive flock(2) on DIR/.lock (the
// file holds the pid of the run), taken before anything is written there, held until
// the run ends and then removed (a killed run leaves it, unlocked). A second run into the same folder is refused while the first
// runs; a reader that finds run.json "running" and the lock free knows that the run's
// process died (docs/outputs.md).
#pragma once

#include <stdexcept>
#include <string>

namespace swarmsim::cli {

/// The folder is locked by another live process: what() is "DIR is in use by a running
/// run (pid N)".
class FolderInUse : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Holds the lock on one output folder for its lifetime (not copyable).
class RunLock {
 public:
  /// Locks `dir` (which must exist): throws FolderInUse if another process holds the
  /// lock, OutputError (core/output_file.h) if DIR/.lock cannot be written.
  explicit RunLock(const std::string& dir);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  std::string path_;  // DIR/.lock
  int fd_ = -1;       // open close-on-exec: the participants do not hold the lock
};

}  // namespace swarmsim::cli
