// The progress of a run while it goes: sim time, share, real-time factor and ETA, as one
// line redrawn in place on a terminal or as plain lines for logs (CI), and a last line
// when the run ends (also when it ends early).
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/time.h"

namespace swarmsim::cli {

/// How `swarmsim run --progress` shows progress.
enum class ProgressMode {
  kAuto,   ///< kTty when stderr is a terminal, else kPlain
  kTty,    ///< one line redrawn in place
  kPlain,  ///< a line every 10 % of the sim time or 30 s of wall time, whichever first
  kNone,   ///< nothing
};

/// The names of ProgressMode (auto, tty, plain, none).
const EnumTable<ProgressMode>& ProgressModeNames();

/// `mode` with kAuto decided by whether stderr is a terminal (`stderr_is_tty`).
ProgressMode ResolveProgressMode(ProgressMode mode, bool stderr_is_tty);

/// The status after `wall_s` seconds of wall time at sim time `t_ns` of a run planned
/// to end at `end_ns`: "  sim     12.3 s / 60.0 s   21%     45.2x real time   ETA    1.1 s ";
/// the rate and ETA read "--" until 1 s of wall time and 1 % of the sim time have passed
/// (earlier estimates are noise).
std::string FormatProgress(TimeNs t_ns, TimeNs end_ns, double wall_s);

/// The last line of a run that ended at sim time `t_ns` after `wall_s` seconds:
/// "  sim    118.0 s / 300.0 s  ended     24.1x real time in 4.9 s".
std::string FormatEnded(TimeNs t_ns, TimeNs end_ns, double wall_s);

/// Progress display of one run.
class Progress {
 public:
  /// `end_ns` is the planned sim end [ns]; `mode` is resolved (not kAuto); lines go to
  /// `out` (not owned; stderr by default).
  Progress(TimeNs end_ns, ProgressMode mode, std::FILE* out = stderr);
  /// Reports that sim time `t_ns` has been reached (tty: redraws at most 5 times a second).
  void Update(TimeNs t_ns);
  /// Writes the last line (the sim time the run ended at), unless nothing was shown.
  void Finish();

 private:
  TimeNs end_ns_;
  ProgressMode mode_;
  std::FILE* out_;
  TimeNs t_ns_ = 0;
  int next_tenth_ = 1;  // plain: the next 10 % mark to report
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace swarmsim::cli
