#include "swarmsim/scenario/scenario.h"

#include "swarmsim/core/check.h"

namespace swarmsim::scenario {

TimeNs Scenario::duration_ns() const { return SecondsToNs(resolved["duration_s"].as<double>()); }

TimeNs Scenario::step_ns() const { return MillisToNs(resolved["cosim"]["step_ms"].as<double>()); }

std::vector<Vec3> Scenario::initial_positions() const {
  std::vector<Vec3> out;
  for (const YAML::Node& p : resolved["uavs"]["positions_m"]) {
    out.emplace_back(p[0].as<double>(), p[1].as<double>(), p[2].as<double>());
  }
  return out;
}

YAML::Node Scenario::module(int index) const {
  const YAML::Node modules = resolved["modules"];
  SWARMSIM_DEMAND(index >= 0 && static_cast<std::size_t>(index) < modules.size());
  return modules[static_cast<std::size_t>(index)];
}

Scenario LoadResolved(const std::string& path) {
  return Scenario{path, params::LoadYamlFile(path), {}};
}

std::string ToYaml(const Scenario& scenario) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << scenario.resolved;
  return std::string(out.c_str()) + "\n";
}

}  // namespace swarmsim::scenario
