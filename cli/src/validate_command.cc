#include <iostream>

#include "swarmsim/cli/catalogue.h"
#include "swarmsim/cli/commands.h"

namespace swarmsim::cli {

int ValidateScenario(const std::string& scenario_path, bool print_resolved,
                     const std::vector<std::string>& sets) {
  try {
    const scenario::Scenario s = LoadScenario(scenario_path, sets);
    if (print_resolved) {
      std::cout << scenario::ToYaml(s);
    } else {
      std::cout << scenario_path << ": valid (" << s.uav_count() << " UAVs, "
                << scenario::RunTable().Bind(s.resolved).duration_s << " s, "
                << s.resolved["modules"].size() << " module(s))\n";
    }
    return 0;
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

}  // namespace swarmsim::cli
