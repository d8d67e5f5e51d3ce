// A baseline file of `swarmsim check` (docs/check.md): JSON, editable by hand, one or
// more scenarios keyed by their path relative to the file's folder, each with the
// seeds it was recorded with and, per metric, the recorded value (one seed) or sample
// (mean, sd, n and the values, several seeds) and its tolerance:
//
//   {
//     "scenarios": {
//       "takeoff.yaml": {
//         "what": "4 UAVs take off",
//         "seed": 7,
//         "seeds": 1,
//         "metrics": {
//           "takeoff.plan.takeoff_time_s": {"baseline": 31.4, "tolerance": {"abs": 0.01}},
//           ...
//
// BaselineFileText writes a fixed layout (one metric per line, keys in path order,
// numbers as their shortest exact text), so that recording the same runs twice leaves
// the file byte for byte the same.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "swarmsim/cli/run_metrics.h"
#include "swarmsim/cli/sample_statistics.h"
#include "swarmsim/cli/tolerance.h"

namespace swarmsim::cli {

/// One metric's baseline.
struct MetricBaseline {
  SampleSummary sample;         ///< one seed: n 1, mean the value; several: over the seeds
  std::vector<double> samples;  ///< the recorded values in seed order (may be empty by hand)
  Tolerance tolerance;          ///< how far it may move unnoticed
};

/// One scenario's baseline.
struct ScenarioBaseline {
  std::string what;                               ///< what the scenario shows, one line ("" none)
  std::uint64_t seed = 0;                         ///< first seed of the recorded runs
  int seeds = 1;                                  ///< number of runs, seeds seed, seed + 1, ...
  std::map<std::string, MetricBaseline> metrics;  ///< by dotted metric path
};

/// A whole baseline file.
struct BaselineFile {
  /// By scenario path relative to the file's folder ("../scenarios/a.yaml").
  std::map<std::string, ScenarioBaseline> scenarios;
};

/// Reads baseline file text as if it were the file `path`. Throws
/// params::ValidationError with one `path:line: key: problem` line per error, e.g.
/// `b.json:12: scenarios["a.yaml"].metrics["engine.crashes"].tolerance: needs abs or rel`.
BaselineFile ParseBaselineFile(const std::string& text, const std::string& path);

/// Reads the baseline file `path` (ParseBaselineFile); throws the same when it cannot
/// be read.
BaselineFile ReadBaselineFile(const std::string& path);

/// The file's text in its fixed layout (above), ending with a newline.
std::string BaselineFileText(const BaselineFile& file);

/// The baseline that `runs` (seeds `seed`, `seed` + 1, ... `seeds` of them) record,
/// over `previous` (null: none): every metric the runs report, with the tolerance
/// `previous` gives it, else its default (DefaultTolerance); `what` kept.
ScenarioBaseline RecordScenario(const ScenarioBaseline* previous, const ScenarioRuns& runs,
                                std::uint64_t seed, int seeds);

}  // namespace swarmsim::cli
