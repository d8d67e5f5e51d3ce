#include "swarmsim/cli/outputs_section.h"

namespace swarmsim::cli {

const params::Table<OutputsParams>& OutputsTable() {
  using O = OutputsParams;
  static const auto table =
      params::Table<O>()
          .Number("trajectory_rate_hz", &O::trajectory_rate_hz, 0, 10000,
                  "rows per UAV and second in trajectories.csv (0 = none; at most one per step)")
          .Flag("lcm_log", &O::lcm_log, "record every bus message of the run in lcm.log");
  return table;
}

}  // namespace swarmsim::cli
