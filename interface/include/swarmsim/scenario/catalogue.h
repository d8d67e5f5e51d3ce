// The scenario catalogue: the schema of a whole scenario file, assembled from the
// sections and modules the components declare (interface/ declares the run, the
// lockstep and the faults; world/, engine/, netsim/, the formation library and
// the command line their own sections; every module its descriptor). Loading a
// scenario through it validates every key (`file:line: key: problem`), runs the
// cross-checks, fills in every default and computed value (resolvers), and
// yields the file written as scenario.resolved.yaml.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "swarmsim/core/schema.h"
#include "swarmsim/scenario/module_descriptor.h"
#include "swarmsim/scenario/overrides.h"
#include "swarmsim/scenario/scenario.h"

namespace swarmsim::scenario {

class Catalogue;

/// What a cross-check or a resolver sees: the scenario as written and as resolved,
/// the catalogue, and where to report problems.
class CheckContext {
 public:
  CheckContext(const Catalogue& catalogue, std::string path, const YAML::Node& written,
               YAML::Node& resolved, std::vector<std::string>& errors,
               std::vector<std::string>& warnings)
      : catalogue_(catalogue),
        path_(std::move(path)),
        written_(written),
        resolved_(resolved),
        errors_(errors),
        warnings_(warnings) {}

  /// The catalogue the scenario is checked against (e.g. to look up other modules).
  const Catalogue& catalogue() const { return catalogue_; }
  /// The scenario file.
  const std::string& path() const { return path_; }
  /// The scenario as the user wrote it.
  const YAML::Node& written() const { return written_; }
  /// The resolved scenario (resolvers may add computed keys).
  YAML::Node& resolved() { return resolved_; }
  /// Reports `problem` at dotted key `key` (e.g. "modules[2].params.trigger"), on the
  /// line where the key is written, else where its nearest written parent is.
  void Error(const std::string& key, const std::string& problem);
  /// True if the user wrote dotted key `key` (not only its default).
  bool Written(const std::string& key) const;
  /// Reports a risk that does not make the scenario invalid, as `file:line: key: warning:
  /// risk` (located like Error).
  void Warning(const std::string& key, const std::string& risk);
  /// True once any error was reported.
  bool failed() const { return !errors_.empty(); }

 private:
  const Catalogue& catalogue_;
  std::string path_;
  const YAML::Node& written_;
  YAML::Node& resolved_;
  std::vector<std::string>& errors_;
  std::vector<std::string>& warnings_;
};

/// A whole-scenario check or a resolver (adds computed keys to the resolved scenario).
using ScenarioHook = std::function<void(CheckContext&)>;

/// The assembled scenario schema. Build once (Add...), then use from any thread.
class Catalogue {
 public:
  Catalogue() = default;
  Catalogue(const Catalogue&) = delete;  // its module list refers to itself
  Catalogue& operator=(const Catalogue&) = delete;

  /// Top-level keys (the fields of `schema`, in order, at the root of the file).
  Catalogue& AddKeys(const std::shared_ptr<const params::Schema>& schema);
  /// A top-level map `key:`, always present in the resolved scenario.
  Catalogue& AddSection(std::string key, std::shared_ptr<const params::Schema> schema,
                        std::string doc);
  /// A top-level list `key:` of maps, each checked against `element`.
  Catalogue& AddList(std::string key, std::shared_ptr<const params::Schema> element,
                     std::string doc);
  /// An algorithm module (an entry of `modules:`); the modules list is the last key.
  Catalogue& AddModule(ModuleDescriptor module);
  /// A check of the whole scenario, run after every key was validated.
  Catalogue& AddCheck(ScenarioHook check);
  /// A resolver, run after the checks passed: it computes keys of the resolved scenario.
  Catalogue& AddResolver(ScenarioHook resolver);

  /// Reads and validates the file `path`. Throws ScenarioError (`file:line: key:
  /// problem` lines) for invalid scenarios and unreadable files.
  Scenario Load(const std::string& path) const;
  /// The same with command-line `overrides` set before validation; errors about a set
  /// key name its --set (NameOverrides).
  Scenario Load(const std::string& path, const std::vector<Override>& overrides) const;
  /// Validates YAML text as if it were the file `path`.
  Scenario LoadFromString(const std::string& text, const std::string& path) const;

  /// The schema of the whole file (the modules list included).
  const params::Schema& schema() const;
  /// The module named `name`, or null.
  const ModuleDescriptor* Module(const std::string& name) const;
  /// Every module, in registration order.
  const std::vector<ModuleDescriptor>& modules() const { return modules_; }

  /// Every key as Markdown (docs/scenario.md is this text).
  std::string Markdown() const;
  /// Every key and module as JSON: {"schema": ..., "modules": [{"name", "program", "doc",
  /// "params", "commands", "sends_commands", "metrics"}, ...]}.
  nlohmann::json Json() const;

 private:
  std::shared_ptr<const params::Schema> ModuleEntry(const std::string& name) const;
  void Rebuild();
  Scenario Resolve(const YAML::Node& root, const std::string& path) const;

  params::Schema root_;  // without the modules list
  std::vector<ModuleDescriptor> modules_;
  std::vector<ScenarioHook> checks_;
  std::vector<ScenarioHook> resolvers_;
  params::Schema full_;  // root_ + the modules list, rebuilt by every Add...
};

/// Why the module named `module` (its `name:`) of the resolved scenario `scenario` cannot
/// take bus command `command`, from the modules' descriptors in `catalogue`: the command
/// is unknown, no module has that name, its kind takes no such command, or its entry is
/// configured not to (CommandSpec::refusal). "" when it can.
std::string CommandRefusal(const Catalogue& catalogue, const YAML::Node& scenario,
                           const std::string& module, const std::string& command);

}  // namespace swarmsim::scenario
