// The files a run writes while it runs, from what the coordinator observes on
// the bus: events.jsonl, trajectories.csv and, on request, lcm.log. Rows are
// flushed regularly, so a failed run leaves them readable.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "swarmsim/cosim/participant.h"

namespace lcm {
class LogFile;
}

namespace swarmsim::cli {

/// Writes the outputs of one run into its folder.
class RunOutputs {
 public:
  /// `names` maps participant id to name (the "source" of events).
  RunOutputs(const std::string& out_dir, double trajectory_rate_hz, bool lcm_log,
             std::map<std::int32_t, std::string> names, std::int64_t step_ns);
  ~RunOutputs();

  /// Consumes the observed messages of one completed step.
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
  std::map<std::int32_t, std::string> names_;
  std::int64_t step_ns_;
  std::int64_t sample_period_ns_;   // 0 = no trajectories
  std::int64_t next_sample_ns_ = 0;
  std::int64_t log_event_number_ = 0;
  std::int64_t events_written_ = 0;
  std::vector<PendingEvent> pending_;
  std::map<std::string, std::string> metrics_;
};

}  // namespace swarmsim::cli
