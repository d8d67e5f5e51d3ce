// One status line on the terminal while a run goes: sim time, real-time
// factor and ETA. Silent when stderr is not a terminal.
#pragma once

#include <chrono>
#include <cstdint>

namespace swarmsim::cli {

/// Progress display of one run.
class Progress {
 public:
  /// `end_ns` is the planned sim end [ns]; `enabled` false keeps it silent.
  Progress(std::int64_t end_ns, bool enabled);
  /// Reports that sim time `t_ns` has been reached (redraws at most 5 times a second).
  void Update(std::int64_t t_ns);
  /// Ends the status line.
  void Finish();

 private:
  std::int64_t end_ns_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace swarmsim::cli
