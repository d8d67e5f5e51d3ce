#include "swarmsim/cli/progress.h"

namespace swarmsim::cli {

namespace {

using Clock = std::chrono::steady_clock;

// Plain mode writes at least this often [s of wall time].
constexpr double kPlainPeriodS = 30.0;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

const EnumTable<ProgressMode>& ProgressModeNames() {
  static const EnumTable<ProgressMode> names{{ProgressMode::kAuto, "auto"},
                                             {ProgressMode::kTty, "tty"},
                                             {ProgressMode::kPlain, "plain"},
                                             {ProgressMode::kNone, "none"}};
  return names;
}

ProgressMode ResolveProgressMode(ProgressMode mode, bool stderr_is_tty) {
  if (mode != ProgressMode::kAuto) return mode;
  return stderr_is_tty ? ProgressMode::kTty : ProgressMode::kPlain;
}

std::string FormatProgress(TimeNs t_ns, TimeNs end_ns, double wall_s) {
  const double sim_s = NsToSeconds(t_ns), end_s = NsToSeconds(end_ns);
  const double share = end_s > 0 ? sim_s / end_s : 1.0;
  char line[160];
  if (wall_s < 1.0 || share < 0.01) {
    std::snprintf(line, sizeof line,
                  "  sim %8.1f s / %.1f s  %3.0f%%        --x real time   ETA     -- s ", sim_s,
                  end_s, 100 * share);
  } else {
    const double rtf = sim_s / wall_s;
    std::snprintf(line, sizeof line,
                  "  sim %8.1f s / %.1f s  %3.0f%%   %7.1fx real time   ETA %6.1f s ", sim_s, end_s,
                  100 * share, rtf, (end_s - sim_s) / rtf);
  }
  return line;
}

std::string FormatEnded(TimeNs t_ns, TimeNs end_ns, double wall_s) {
  const double sim_s = NsToSeconds(t_ns);
  char line[160];
  std::snprintf(line, sizeof line, "  sim %8.1f s / %.1f s  ended   %7.1fx real time in %.1f s",
                sim_s, NsToSeconds(end_ns), wall_s > 0 ? sim_s / wall_s : 0.0, wall_s);
  return line;
}

Progress::Progress(TimeNs end_ns, ProgressMode mode, std::FILE* out)
    : end_ns_(end_ns), mode_(mode), out_(out), start_(Clock::now()), last_draw_(start_) {}

void Progress::Update(TimeNs t_ns) {
  t_ns_ = t_ns;
  if (mode_ != ProgressMode::kTty && mode_ != ProgressMode::kPlain) return;
  const auto now = Clock::now();
  const double wall_s = Seconds(now - start_);
  if (mode_ == ProgressMode::kTty) {
    if (now - last_draw_ < std::chrono::milliseconds(200)) return;
    last_draw_ = now;
    std::fprintf(out_, "\r%s", FormatProgress(t_ns, end_ns_, wall_s).c_str());
    return;
  }
  // Plain: one line per 10 % mark passed, or after 30 s without one.
  const double tenths = end_ns_ > 0 ? 10.0 * static_cast<double>(t_ns) / end_ns_ : 10.0;
  const bool mark = tenths >= next_tenth_ && next_tenth_ < 10;  // 100 %: the last line
  if (!mark && Seconds(now - last_draw_) < kPlainPeriodS) return;
  while (next_tenth_ <= tenths) ++next_tenth_;
  last_draw_ = now;
  std::fprintf(out_, "swarmsim:%s\n", FormatProgress(t_ns, end_ns_, wall_s).c_str());
  std::fflush(out_);
}

void Progress::Finish() {
  if (mode_ != ProgressMode::kTty && mode_ != ProgressMode::kPlain) return;
  const std::string ended = FormatEnded(t_ns_, end_ns_, Seconds(Clock::now() - start_));
  if (mode_ == ProgressMode::kTty) {
    std::fprintf(out_, "\r%-80s\n", ended.c_str());
  } else {
    std::fprintf(out_, "swarmsim:%s\n", ended.c_str());
  }
  std::fflush(out_);
}

}  // namespace swarmsim::cli
