#include "progress.h"

#include <cstdio>

namespace swarmsim::cli {

Progress::Progress(std::int64_t end_ns, bool enabled)
    : end_ns_(end_ns), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void Progress::Update(std::int64_t t_ns) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  const double wall_s = std::chrono::duration<double>(now - start_).count();
  const double sim_s = static_cast<double>(t_ns) * 1e-9, end_s = static_cast<double>(end_ns_) * 1e-9;
  const double rtf = wall_s > 0 ? sim_s / wall_s : 0;
  const double eta_s = rtf > 0 ? (end_s - sim_s) / rtf : 0;
  std::fprintf(stderr, "\r  sim %8.1f s / %.1f s  %3.0f%%   %7.1fx real time   ETA %6.1f s ", sim_s, end_s,
               end_s > 0 ? 100 * sim_s / end_s : 100.0, rtf, eta_s);
  drawn_ = true;
}

void Progress::Finish() {
  if (drawn_) std::fprintf(stderr, "\r%80s\r", "");
}

}  // namespace swarmsim::cli
