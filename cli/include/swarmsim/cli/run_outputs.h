// The files a run writes while it runs, from what the coordinator observes on
// the bus: events.jsonl (sim_event_batch_t on EVENTS, in (t_ns, sender, step, seq)
// order), trajectories.csv (swarm_state_t on SWARM_STATE at
// outputs.trajectory_rate_hz) and, on request, lcm.log (every data message). Rows
// are flushed every 100 steps, so a failed run leaves them readable. Every write is
// checked: a file that cannot be written throws OutputError (core/output_file.h), and
// each file still ends with a whole line (lcm.log: a whole event).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "swarmsim/cli/outputs_section.h"
#include "swarmsim/cli/run_plan.h"
#include "swarmsim/core/output_file.h"
#include "swarmsim/core/time.h"
#include "swarmsim/cosim/participant.h"

namespace lcm {
class LogFile;
}

namespace swarmsim::cli {

/// Writes the outputs of one run into its folder.
class RunOutputs {
 public:
  /// Creates (truncates) events.jsonl, trajectories.csv and, when `files.lcm_log` is
  /// set, lcm.log. `step_ns` is the exchange step of the run [ns]. Events of the kinds
  /// in `outputs.exclude_events` are not written (lcm.log still holds them). Throws
  /// OutputError if a file cannot be created.
  RunOutputs(const OutputFiles& files, const OutputsParams& outputs, TimeNs step_ns);
  ~RunOutputs();
  RunOutputs(const RunOutputs&) = delete;
  RunOutputs& operator=(const RunOutputs&) = delete;

  /// Consumes the observed messages of one completed step: events wait until no
  /// earlier one can come (a participant may stamp events up to one window back),
  /// swarm states become trajectory rows at the sample rate, METRICS are kept. Throws
  /// OutputError.
  void OnStep(const cosim::Window& window, const cosim::Inputs& inputs);
  /// Writes the rows and events taken so far (whole lines) to the files; throws
  /// OutputError.
  void Flush();
  /// Writes what is still buffered and closes every file; throws OutputError.
  void Finish();

  /// Events written so far.
  std::int64_t events_written() const { return events_written_; }
  /// The METRICS objects received, by participant name.
  const std::map<std::string, std::string>& metrics() const { return metrics_; }

 private:
  struct PendingEvent {
    std::int64_t t_ns, step;
    std::int32_t sender, seq, index;
    std::string line;
  };
  void TakeEvents(const cosim::Message& message);
  void TakeState(const cosim::Message& message);
  void FlushEventsBefore(std::int64_t t_ns);
  [[noreturn]] void FailLog(int error);

  AppendFile events_;
  AppendFile trajectories_;
  std::string log_path_;  // lcm.log ("" if none)
  std::unique_ptr<lcm::LogFile> log_;
  std::int64_t log_whole_bytes_ = 0;  // lcm.log bytes up to the last flushed event
  TimeNs step_ns_;
  TimeNs sample_period_ns_;  // 0 = no trajectories
  std::set<std::string> excluded_kinds_;
  TimeNs next_sample_ns_ = 0;
  std::int64_t log_event_number_ = 0;
  std::int64_t events_written_ = 0;
  std::vector<PendingEvent> pending_;
  std::map<std::string, std::string> metrics_;
};

}  // namespace swarmsim::cli
