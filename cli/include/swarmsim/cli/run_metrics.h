// The metrics of a run as `swarmsim check` compares them: every numeric leaf of
// run.json `metrics` (engine, netsim, every module, Python modules' own metrics) by
// its dotted path, arrays by index ("muscop.wait_s_mean.1"), each with its class
// (count, time, rate, value or host), and the values of a scenario's runs over seeds.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "swarmsim/cli/tolerance.h"
#include "swarmsim/scenario/catalogue.h"
#include "swarmsim/scenario/scenario.h"

namespace swarmsim::cli {

/// Every number under `metrics` (run.json's `metrics` object) by dotted path, in path
/// order; booleans, strings and nulls are left out.
std::map<std::string, double> NumericLeaves(const nlohmann::json& metrics);

/// The class of each metric of one scenario's runs. A module's metric takes the kind
/// its descriptor declares (MetricSpec; the longest declared key that the path starts
/// with, `[]` matching an index); any other metric is classed by its name: the word
/// cpu or wall a host measurement, a time unit suffix (`_s`, `_ms`, `_us`, `_ns`) a
/// time, the word ratio, rate, fraction or share a rate, an integer a count, anything
/// else a value (words: the parts of the name between underscores).
class MetricClasses {
 public:
  /// The modules of `scenario` (resolved), by participant name, from `catalogue`.
  MetricClasses(const scenario::Scenario& scenario, const scenario::Catalogue& catalogue);

  /// The class of metric `path` (dotted, as NumericLeaves gives it) whose value in
  /// run.json is `leaf`.
  MetricClass Of(const std::string& path, const nlohmann::json& leaf) const;

 private:
  std::map<std::string, const scenario::ModuleDescriptor*> modules_;  // by participant name
};

/// One metric over the runs of a scenario.
struct MetricSamples {
  MetricClass metric;          ///< its class (from the first run that reported it)
  std::vector<double> values;  ///< one per run that reported it, in seed order
};

/// The metrics of a scenario's runs over seeds, host measurements left out.
struct ScenarioRuns {
  double step_s = 0;                             ///< the scenario's lockstep step [s]
  int runs = 0;                                  ///< runs added
  std::map<std::string, MetricSamples> metrics;  ///< by dotted path

  /// Adds one run's run.json `metrics` object, each metric classed by `classes`.
  void Add(const nlohmann::json& metrics, const MetricClasses& classes);
};

}  // namespace swarmsim::cli
