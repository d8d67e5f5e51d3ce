// Helpers of the MUSCOP integration tests: run a scenario of scenarios/muscop/, read its events.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_helpers.h"

namespace swarmsim::testing {

/// A finished MUSCOP run.
struct MuscopRun {
  std::string out;         ///< output folder
  nlohmann::json metrics;  ///< run.json metrics.muscop
  nlohmann::json run;      ///< the whole run.json
};

/// Runs scenarios/muscop/<scenario>.yaml into a fresh folder (named with `tag`); expects exit code
/// 0.
MuscopRun RunMuscop(const std::string& scenario, const std::string& tag = "");

/// Expects events.jsonl, trajectories.csv, radio.csv and the metrics of `a` and `b` to be
/// identical.
void ExpectBitIdentical(const MuscopRun& a, const MuscopRun& b);

}  // namespace swarmsim::testing
