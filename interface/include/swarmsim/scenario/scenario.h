// A scenario as the participants read it: the resolved file the coordinator wrote
// (scenario.resolved.yaml), every default filled in, every file path absolute and
// the UAVs' ground positions computed. Reading it does not validate it again: the
// coordinator did (scenario::Catalogue, catalogue.h); each component binds its own
// section with its own parameter table.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "swarmsim/core/schema.h"
#include "swarmsim/core/time.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::scenario {

/// Invalid scenario: what() holds one `file:line: key: problem` line per error.
using ScenarioError = params::ValidationError;

/// A validated, resolved scenario.
struct Scenario {
  std::string path;     ///< file it was read from
  YAML::Node resolved;  ///< every key present, defaults filled in
  /// Risks the checks found in a valid scenario, one `file:line: key: warning: ...` line
  /// each (empty when read with LoadResolved).
  std::vector<std::string> warnings;

  /// Seed of every random stream of the run.
  std::uint64_t seed() const { return resolved["seed"].as<std::uint64_t>(); }
  /// Run length [ns].
  TimeNs duration_ns() const;
  /// Exchange step of the lockstep [ns].
  TimeNs step_ns() const;
  /// Number of UAVs.
  int uav_count() const { return resolved["uavs"]["count"].as<int>(); }
  /// Ground position of every UAV before take-off, by id, ENU [m] (`uavs.positions_m`).
  std::vector<Vec3> initial_positions() const;
  /// Entry `index` of `modules:` (aborts if out of range).
  YAML::Node module(int index) const;
};

/// Reads a resolved scenario file (no validation; see Catalogue::Load for that).
/// Throws ScenarioError when it cannot be read or parsed.
Scenario LoadResolved(const std::string& path);

/// The resolved scenario as YAML text, as written to scenario.resolved.yaml.
std::string ToYaml(const Scenario& scenario);

}  // namespace swarmsim::scenario
