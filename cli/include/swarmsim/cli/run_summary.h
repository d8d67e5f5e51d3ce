// What a run reports: run.json (what ran, how long it took, how it ended, every
// participant's metrics) and the lines `swarmsim run` prints at its end.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "swarmsim/cli/run_health.h"
#include "swarmsim/cli/run_plan.h"
#include "swarmsim/core/time.h"

namespace swarmsim::cli {

/// One participant, as reported in run.json.
struct ParticipantReport {
  std::int32_t id = 0;  ///< participant id
  std::string name;     ///< participant name
  std::string program;  ///< executable
  double busy_s = 0;    ///< wall time spent in its model [s]
};

/// Everything run.json reports.
struct RunReport {
  std::string status = "running";  ///< "running", "completed", "failed" or "interrupted"
  std::string failed_participant;  ///< who failed ("" if none)
  std::string failure;             ///< why (empty if none)
  std::string scenario_path;       ///< scenario file as given
  std::string scenario_name;       ///< its `name:`
  std::string run_id;              ///< run id on the bus
  std::string bus;                 ///< the bus: "shm://<name>" or the LCM URL
  std::uint64_t seed = 0;          ///< seed of the run
  int uav_count = 0;               ///< swarm size
  TimeNs sim_time_ns = 0;          ///< sim time reached [ns]
  double wall_time_s = 0;          ///< wall time from first STEP to the end [s]
  std::int64_t steps = 0;          ///< lockstep steps completed
  TimeNs step_ns = 0;              ///< exchange step [ns]
  bool ended_early = false;        ///< every module reported done before duration_s
  std::vector<ParticipantReport> participants;    ///< in id order
  std::vector<std::pair<std::string, int>> cpus;  ///< process name -> pinned CPU (empty: none)
  std::map<std::string, std::string> participant_metrics;  ///< METRICS JSON by participant name
  std::int64_t events = 0;                                 ///< lines in events.jsonl
  int buildings = 0;                     ///< building footprints of world.buildings
  int default_height_buildings = 0;      ///< of them, standing world.default_building_height_m
  double default_building_height_m = 0;  ///< that height [m]
};

/// The report of `plan` before it starts (status "running"); `scenario_path` as given.
RunReport StartReport(const RunPlan& plan, const std::string& scenario_path);

/// The health of the run (run_health.h) from the engine's metrics; nullopt before the
/// end or without them.
std::optional<RunHealth> Health(const RunReport& report);

/// `report` as run.json's object (docs/outputs.md), keys in their documented order.
nlohmann::ordered_json RunJson(const RunReport& report);

/// Writes RunJson(report) to `path` (atomically: written aside, then renamed); throws
/// OutputError (core/output_file.h) if it cannot, the previous run.json left as it was.
void WriteRunJson(const std::string& path, const RunReport& report);

/// What a completed run prints: "swarmsim: 10 UAVs, 76.9 s simulated in 0.67 s (114.8x
/// real time), every module done\nswarmsim: health: 0 UAV collisions, 0 crashes, 0 near
/// misses, 0 failed, 0 lost\nswarmsim: outputs in DIR/ (run.json, ...)\n" (the health line
/// when the engine reported its metrics; before the outputs, a world line when buildings
/// stand the default height).
std::string CompletionSummary(const RunReport& report, const OutputFiles& files);

/// What a failed or interrupted run prints on stderr: the status and reason, the last
/// lines of the failed participant's log (`log_tail`, when it is named) and where the
/// outputs are.
std::string FailureSummary(const RunReport& report, const OutputFiles& files,
                           const std::string& log_tail);

}  // namespace swarmsim::cli
