#include "swarmsim/cli/progress.h"

#include <cstdio>

namespace swarmsim::cli {

std::string FormatProgress(TimeNs t_ns, TimeNs end_ns, double wall_s) {
  const double sim_s = NsToSeconds(t_ns), end_s = NsToSeconds(end_ns);
  const double rtf = wall_s > 0 ? sim_s / wall_s : 0;
  const double eta_s = rtf > 0 ? (end_s - sim_s) / rtf : 0;
  char line[160];
  std::snprintf(line, sizeof line,
                "  sim %8.1f s / %.1f s  %3.0f%%   %7.1fx real time   ETA %6.1f s ", sim_s, end_s,
                end_s > 0 ? 100 * sim_s / end_s : 100.0, rtf, eta_s);
  return line;
}

Progress::Progress(TimeNs end_ns, bool enabled)
    : end_ns_(end_ns),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void Progress::Update(TimeNs t_ns) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  const double wall_s = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "\r%s", FormatProgress(t_ns, end_ns_, wall_s).c_str());
  drawn_ = true;
}

void Progress::Finish() {
  if (drawn_) std::fprintf(stderr, "\r%80s\r", "");
}

}  // namespace swarmsim::cli
