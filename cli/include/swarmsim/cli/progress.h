// One status line on the terminal while a run goes: sim time, real-time factor
// and ETA, redrawn in place on stderr.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "swarmsim/core/time.h"

namespace swarmsim::cli {

/// The status line after `wall_s` seconds of wall time at sim time `t_ns` of a run
/// planned to end at `end_ns`: "  sim     12.3 s / 60.0 s   21%     45.2x real time
/// ETA    1.1 s " (no carriage return; rates 0 while no wall time has passed).
std::string FormatProgress(TimeNs t_ns, TimeNs end_ns, double wall_s);

/// Progress display of one run.
class Progress {
 public:
  /// `end_ns` is the planned sim end [ns]; `enabled` false keeps it silent (e.g. when
  /// stderr is not a terminal).
  Progress(TimeNs end_ns, bool enabled);
  /// Reports that sim time `t_ns` has been reached (redraws at most 5 times a second).
  void Update(TimeNs t_ns);
  /// Clears the status line if one was drawn.
  void Finish();

 private:
  TimeNs end_ns_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace swarmsim::cli
