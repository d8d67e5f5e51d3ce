// run.json: what ran, how long it took, how it ended, and every participant's metrics.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace swarmsim::cli {

/// One participant, as reported in run.json.
struct ParticipantReport {
  std::int32_t id;      ///< participant id
  std::string name;     ///< participant name
  std::string program;  ///< executable
  double busy_s = 0;    ///< wall time spent in its model [s]
};

/// Everything run.json reports.
struct RunReport {
  std::string status = "running";  ///< "completed", "failed" or "interrupted"
  std::string failed_participant;  ///< who failed ("" if none)
  std::string failure;             ///< why (empty if none)
  std::string scenario_path;       ///< scenario file as given
  std::string scenario_name;       ///< its `name:`
  std::string run_id;              ///< run id on the bus
  std::string bus;                 ///< the bus: "shm://<name>" or the LCM URL
  std::uint64_t seed = 0;          ///< seed of the run
  int uav_count = 0;               ///< swarm size
  double sim_time_s = 0;           ///< sim time reached [s]
  double wall_time_s = 0;          ///< wall time from first STEP to the end [s]
  std::int64_t steps = 0;          ///< lockstep steps completed
  double step_s = 0;               ///< exchange step [s]
  bool ended_early = false;        ///< every module reported done before duration_s
  std::vector<ParticipantReport> participants;
  std::vector<std::pair<std::string, int>> cpus;  ///< process name -> pinned CPU (empty: not pinned)
  std::map<std::string, std::string> participant_metrics;  ///< METRICS JSON by participant name
  std::int64_t events = 0;         ///< lines in events.jsonl
};

/// Writes `report` to `path` as JSON (atomically: written aside, then renamed).
void WriteRunJson(const std::string& path, const RunReport& report);

}  // namespace swarmsim::cli
