// The health of a run: what went wrong for its UAVs (collisions, crashes, near misses,
// failures, lost UAVs), counted from the engine's metrics and the way the run ended.
// run.json reports it as `health`, `swarmsim run` prints it in its summary, and
// `--fail-on` turns chosen conditions into exit status 3 (docs/outputs.md).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/core/enum_table.h"

namespace swarmsim::cli {

/// A condition `--fail-on` can name.
enum class HealthCondition {
  kCollision,  ///< "collision": two UAVs touched (each pair and contact once)
  kCrash,      ///< "crash": an impact above engine.crash_speed_mps (one per UAV)
  kNearMiss,   ///< "near_miss": two UAVs closer than engine.near_miss_m (per pair and approach)
  kFailed,     ///< "failed": a UAV crashed, lost a motor or ran out of battery
  kLost,       ///< "lost": a UAV that flew and did not fail is not on the ground at the end
               ///< although it was landing or every module had reported done
};
/// Names of HealthCondition: "collision", "crash", "near_miss", "failed", "lost".
const EnumTable<HealthCondition>& HealthConditionNames();

/// How many times each condition held in a run.
struct RunHealth {
  std::int64_t uav_collisions = 0;  ///< UAV-UAV contacts, per pair
  std::int64_t crashes = 0;         ///< crashes (UAVs)
  std::int64_t near_misses = 0;     ///< near misses, per pair
  std::int64_t failed_uavs = 0;     ///< UAVs failed
  std::int64_t lost_uavs = 0;       ///< UAVs lost

  /// The count of `condition`.
  std::int64_t Count(HealthCondition condition) const;
  /// As run.json's `health` object: {uav_collisions, crashes, near_misses, failed_uavs,
  /// lost_uavs}.
  nlohmann::ordered_json Json() const;
  /// One line for the summary: "46 UAV collisions, 0 crashes, 12 near misses, 0 failed,
  /// 0 lost".
  std::string Text() const;
};

/// The health of a run from the engine's metrics (metrics.engine of run.json, as JSON
/// text); nullopt if the metrics are missing or not the engine's. A UAV left in the air
/// in hold when every module is done (a take-off's result) is not lost; one that was
/// landing and is not on the ground is.
std::optional<RunHealth> HealthOf(const std::string& engine_metrics);

/// The conditions of a `--fail-on` list ("collision,crash"), in the order given, each
/// once. Throws std::invalid_argument "'x' is not one of: collision, crash, near_miss,
/// failed, lost" for an unknown or empty name (the command line puts "--fail-on: " before
/// it).
std::vector<HealthCondition> ParseFailOn(const std::string& list);

/// What `--fail-on` reports about `health`: one line per condition of `fail_on` that
/// held, "swarmsim: --fail-on collision: 46 UAV collisions\n"; "" if none held.
std::string FailOnReport(const RunHealth& health, const std::vector<HealthCondition>& fail_on);

}  // namespace swarmsim::cli
