// Scenario values given on the command line: `--set key.path=value`, applied to the
// scenario as written before it is validated, so that they are checked like the file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace swarmsim::scenario {

/// One `--set key.path=value`.
struct Override {
  std::string text;               ///< as given, e.g. "modules.0.params.period_ms=100"
  std::string key;                ///< as error messages name it, e.g. "modules[0].params.period_ms"
  std::vector<std::string> path;  ///< its segments: "modules", "0", "params", "period_ms"
  YAML::Node value;               ///< the value, read as YAML (a scalar, or flow: [0, 0, 0])
};

/// Parses `text` ("key.path=value": dotted keys, list indices as numbers). Throws
/// ScenarioError "--set TEXT: problem" when it has no '=', an empty key or a value that
/// is not YAML.
Override ParseOverride(const std::string& text);

/// `root` (not changed) with every override set, in order; maps are created as needed, a
/// list index must exist. Throws ScenarioError "--set TEXT: problem" when a path runs
/// through a value that is not a map or list, or past a list's end.
YAML::Node ApplyOverrides(const YAML::Node& root, const std::vector<Override>& overrides);

/// `errors` of validating the overridden scenario `path` with each error about a set key
/// (or below it) said of its --set: "--set TEXT: KEY: problem" instead of "PATH:LINE: ...".
std::vector<std::string> NameOverrides(std::vector<std::string> errors, const std::string& path,
                                       const std::vector<Override>& overrides);

}  // namespace swarmsim::scenario
