// A scenario's runs against its baseline (docs/check.md). One seed: each metric
// passes if it is within its tolerance of the baseline. Several seeds: a metric that
// varies over seeds drifts if its mean moved further than its tolerance and Welch's
// t-test rejects equal means at the family-wise false-alarm rate, Bonferroni-corrected
// over the scenario's tested metrics; a metric constant over the seeds on both sides
// is compared with its tolerance as for one seed. A metric that only some runs report
// (e.g. a figure of whichever UAV became master) is compared by how many runs report
// it: Fisher's exact test, in the same Bonferroni family; its values are not compared.
#pragma once

#include <string>
#include <vector>

#include "swarmsim/cli/baseline_file.h"
#include "swarmsim/cli/run_metrics.h"

namespace swarmsim::cli {

/// Family-wise false-alarm rate of a multi-seed check, per scenario (1 %).
inline constexpr double kFamilyFalseAlarm = 0.01;

/// What became of one metric.
enum class Outcome {
  kPassed,   ///< within its tolerance (several seeds: or not significantly moved)
  kDrifted,  ///< moved further than its tolerance (several seeds: and significantly)
  kMissing,  ///< in the baseline, reported by no run (several seeds: significantly)
  kNew,      ///< reported by the runs, not in the baseline (not compared)
  kPartial,  ///< reported by only some runs, about as often on both sides (not compared)
};

/// One metric's verdict.
struct MetricVerdict {
  std::string metric{};                ///< dotted path
  Outcome outcome = Outcome::kPassed;  ///< what became of it
  /// kDrifted and kMissing: "<scenario>: <metric>: baseline X, measured Y, tolerance Z"
  /// (several seeds: X and Y as "mean ± sd", Welch's p and level after Z; a metric only
  /// some runs report: "baseline in 8 of 8 runs, measured in 0 of 8 runs (Fisher p ...)");
  /// else "".
  std::string line{};
};

/// One scenario's verdict.
struct ScenarioVerdict {
  std::string scenario;                ///< its name in the lines (the baseline file's key)
  std::vector<MetricVerdict> metrics;  ///< every metric of the baseline and the runs, path order
  int tested = 0;    ///< metrics Welch's or Fisher's test compared (Bonferroni's m)
  double alpha = 0;  ///< level of each of those tests: family rate / tested

  /// The paths of the metrics with `outcome`, in path order.
  std::vector<std::string> With(Outcome outcome) const;
  /// True if any metric drifted or is missing.
  bool Failed() const;
};

/// Compares `runs` (one per seed of `baseline`) with `baseline`; `scenario` names it in
/// the lines; `family_false_alarm` is the multi-seed family-wise rate.
ScenarioVerdict CompareScenario(const std::string& scenario, const ScenarioBaseline& baseline,
                                const ScenarioRuns& runs,
                                double family_false_alarm = kFamilyFalseAlarm);

}  // namespace swarmsim::cli
