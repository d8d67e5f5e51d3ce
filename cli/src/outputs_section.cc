#include "swarmsim/cli/outputs_section.h"

#include <algorithm>
#include <cctype>
#include <utility>

#include "swarmsim/core/text.h"

namespace swarmsim::cli {

const params::Table<OutputsParams>& OutputsTable() {
  using O = OutputsParams;
  static const auto table =
      params::Table<O>()
          .Number("trajectory_rate_hz", &O::trajectory_rate_hz, 0, 10000,
                  "rows per UAV and second in trajectories.csv (0 = none; at most one per step)")
          .Flag("lcm_log", &O::lcm_log, "record every bus message of the run in lcm.log")
          .Text("exclude_events", &O::exclude_events,
                "event kinds left out of events.jsonl, comma-separated, e.g. "
                "`command_accepted, command_completed` (the engine's two events per command); "
                "empty = every event");
  return table;
}

std::set<std::string> EventKinds(const std::string& list) {
  std::set<std::string> kinds;
  for (const std::string& piece : SplitAt(list, ',')) {
    if (std::string kind = TrimSpaces(piece); !kind.empty()) kinds.insert(std::move(kind));
  }
  return kinds;
}

void CheckOutputs(scenario::CheckContext& c) {
  const std::string list = c.resolved()["outputs"]["exclude_events"].as<std::string>();
  for (const std::string& kind : EventKinds(list)) {
    const bool word = std::all_of(kind.begin(), kind.end(), [](unsigned char ch) {
      return std::isalnum(ch) != 0 || ch == '_';
    });
    if (!word) {
      c.Error("outputs.exclude_events",
              "'" + kind + "' is not an event kind (letters, digits and _, separated by commas)");
    }
  }
}

}  // namespace swarmsim::cli
