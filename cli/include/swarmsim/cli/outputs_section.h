// The scenario's `outputs:` section: what a run writes besides run.json,
// events.jsonl and radio.csv.
#pragma once

#include <set>
#include <string>

#include "swarmsim/core/params.h"
#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::cli {

/// `outputs:`.
struct OutputsParams {
  double trajectory_rate_hz = 10.0;  ///< rows per UAV and second in trajectories.csv (0 = none)
  bool lcm_log = false;              ///< record every bus message in lcm.log
  std::string exclude_events;        ///< event kinds left out of events.jsonl, comma-separated
};

/// The declaration of `outputs:`.
const params::Table<OutputsParams>& OutputsTable();

/// The kinds of a comma-separated list such as `exclude_events` ("a, b" -> {a, b}).
std::set<std::string> EventKinds(const std::string& list);

/// The scenario check of `outputs:`: each kind of `exclude_events` is a word of letters,
/// digits and '_' (as event kinds are).
void CheckOutputs(scenario::CheckContext& c);

}  // namespace swarmsim::cli
