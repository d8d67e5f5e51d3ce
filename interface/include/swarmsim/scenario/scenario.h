// A scenario: the YAML file a user writes, validated against the schema of
// every component and resolved (every default written out). The CLI validates
// and resolves it; each participant reads the resolved file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarmsim/scenario/schema.h"

namespace swarmsim::scenario {

/// The schema of a whole scenario file (every section of every component).
const Schema& ScenarioSchema();

/// Names of the algorithm modules a scenario may list under `modules:`.
std::vector<std::string> KnownModules();

/// The schema of one `modules:` entry for `module` (one of KnownModules()).
std::shared_ptr<Schema> ModuleEntrySchema(const std::string& module);

/// Every key of a scenario as Markdown (docs/scenario.md is this text).
std::string ScenarioMarkdown();

/// A validated, resolved scenario.
struct Scenario {
  std::string path;       ///< file it was read from
  YAML::Node resolved;    ///< every key present, defaults filled in

  std::uint64_t seed() const { return resolved["seed"].as<std::uint64_t>(); }
  std::int64_t duration_ns() const;   ///< run length [ns]
  std::int64_t step_ns() const;       ///< exchange step [ns]
  int uav_count() const { return resolved["uavs"]["count"].as<int>(); }
};

/// Reads and validates `path`. Throws ScenarioError (`file:line: key: problem` lines)
/// or, for unreadable files and YAML syntax errors, ScenarioError with one line.
Scenario Load(const std::string& path);

/// Validates YAML text as if it were the file `path` (for tests and tools).
Scenario LoadFromString(const std::string& text, const std::string& path);

/// The resolved scenario as YAML text, as written to scenario.resolved.yaml.
std::string ToYaml(const Scenario& scenario);

/// Ground positions of the UAVs before take-off for `uavs.layout` grid and line
/// (ENU m), by UAV id. The formation-shaped layouts need the formation library and
/// are computed by the engine (engine/main/ground_layout_from_scenario.h); for them
/// this throws std::invalid_argument.
std::vector<std::array<double, 3>> InitialPositions(const Scenario& scenario);

}  // namespace swarmsim::scenario
