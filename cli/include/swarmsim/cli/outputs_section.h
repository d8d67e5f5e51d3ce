// The scenario's `outputs:` section: what a run writes besides run.json,
// events.jsonl and radio.csv.
#pragma once

#include "swarmsim/core/params.h"

namespace swarmsim::cli {

/// `outputs:`.
struct OutputsParams {
  double trajectory_rate_hz = 10.0;  ///< rows per UAV and second in trajectories.csv (0 = none)
  bool lcm_log = false;              ///< record every bus message in lcm.log
};

/// The declaration of `outputs:`.
const params::Table<OutputsParams>& OutputsTable();

}  // namespace swarmsim::cli
