// The files a run writes while it runs, from what the coordinator observes on
// the bus: events.jsonl (sim_event_batch_t on EVENTS, in (t_ns, sender, step, seq)
// order), trajectories.csv (swarm_state_t on SWARM_STATE at
// outputs.trajectory_rate_hz) and, on request, lcm.log (every data message). Rows
// are flushed every 100 steps, so a failed run leaves them readable.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "swarmsim/cli/outputs_section.h"
#include "swarmsim/cli/run_plan.h"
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
  /// in `outputs.exclude_events` are not written (lcm.log still holds them).
  RunOutputs(const OutputFiles& files, const OutputsParams& outputs, TimeNs step_ns);
  ~RunOutputs();
  RunOutputs(const RunOutputs&) = delete;
  RunOutputs& operator=(const RunOutputs&) = delete;

  /// Consumes the observed messages of one completed step: events wait until no
  /// earlier one can come (a participant may stamp events up to one window back),
  /// swarm states become trajectory rows at the sample rate, METRICS are kept.
  void OnStep(const cosim::Window& window, const cosim::Inputs& inputs);
  /// Writes what is still buffered and flushes every file.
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

  std::ofstream events_;
  std::ofstream trajectories_;
  std::unique_ptr<lcm::LogFile> log_;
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
