// What an algorithm module tells the rest of swarmsim about itself, in one place:
// its name, its program, its parameters, the checks it needs against the whole
// scenario, the bus commands it takes and the metrics it reports. Each module
// defines one (e.g. swarmsim/muscop/descriptor.h); the command line collects them
// into the scenario catalogue (catalogue.h), and the Python package reads them
// from `swarmsim schema --json`. Nothing below the modules lists modules by hand.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/core/schema.h"

namespace swarmsim::scenario {

class CheckContext;

/// What a metric measures, which decides how a regression check compares it.
enum class MetricKind {
  kCount,  ///< an integer count (compared exactly)
  kTime,   ///< a time or duration [s] (compared within a step)
  kRate,   ///< a ratio or rate (compared relatively)
  kValue,  ///< any other measured value (compared relatively)
  kHost,   ///< measured on the host, e.g. CPU time [s]: differs between runs, not compared
};

/// One metric a module reports in its `metrics` (run.json), by its JSON key.
struct MetricSpec {
  std::string key;                       ///< key in the module's metrics object
  MetricKind kind = MetricKind::kValue;  ///< how it is compared
  std::string doc;                       ///< one line, with the unit
};

/// A command the module takes on the bus (swarm_command_t on SWARM_COMMAND).
struct CommandSpec {
  std::string name;  ///< e.g. "reconfigure"
  std::string doc;   ///< what it does
  /// Why module entry `entry` (resolved) of `scenario` (resolved) cannot take the command
  /// as configured; "" when it can. Null: it always can.
  std::function<std::string(const YAML::Node& scenario, const YAML::Node& entry)> refusal;
};

/// An environment lookup: the value of variable `name`, or nullopt when it is unset.
using EnvLookup = std::function<std::optional<std::string>(const std::string& name)>;

/// What a module's launch may look at besides its own entry.
struct LaunchContext {
  std::string scenario_path;  ///< the scenario file (relative paths start at its folder)
  std::string bin_dir;        ///< the programs' folder (e.g. build/bin)
  EnvLookup env;              ///< the environment of the run (null: nothing is set)
};

/// How to start a module's participant: a program and the arguments before the
/// participant flags.
struct Launch {
  std::string program;                    ///< executable path
  std::vector<std::string> leading_args;  ///< arguments before the participant flags
};

/// One algorithm module, written with designated initialisers
/// (`{.name = "muscop", .doc = ..., .program = ..., .params = ..., .metrics = {...}}`):
/// every member has a default, so a module names only what it has.
struct ModuleDescriptor {
  std::string name{};     ///< the `module:` value, e.g. "muscop"
  std::string doc{};      ///< one line for docs/scenario.md
  std::string program{};  ///< executable in the programs' folder, e.g. "swarmsim-muscop"
  /// Starts the module some other way than `program` (e.g. a Python interpreter);
  /// gets the resolved module entry and the context. Null: start `program`. May throw
  /// std::runtime_error saying what is missing.
  std::function<Launch(const YAML::Node& entry, const LaunchContext& context)> launch{};
  std::shared_ptr<const params::Schema> params{};  ///< the `params:` map
  std::vector<CommandSpec> commands{};             ///< bus commands it takes
  bool sends_commands = false;                     ///< it can send bus commands to other modules
  std::vector<MetricSpec> metrics{};               ///< metrics it reports
  /// Cross-checks of this module's entry against the rest of the scenario (null: none).
  std::function<void(CheckContext&, int module_index)> check{};
};

/// The commands of `descriptor` that module entry `entry` of `scenario` takes as
/// configured (every CommandSpec without a refusal), in declaration order.
std::vector<std::string> AcceptedCommands(const ModuleDescriptor& descriptor,
                                          const YAML::Node& scenario, const YAML::Node& entry);

}  // namespace swarmsim::scenario
