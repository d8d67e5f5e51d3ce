// A small declarative schema for YAML scenarios: keys with types, defaults,
// ranges and documentation. Validation reports `file:line: key: problem` for
// every unknown key, wrong type or out-of-range value, and resolution writes
// every default out, so that scenario.resolved.yaml holds the whole truth.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmsim::scenario {

/// Invalid scenario. what() holds one `file:line: key: problem` line per error.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> errors);
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

class Schema;

/// Where a value sits, for error messages.
struct Where {
  std::string file;  ///< scenario file path
  std::string key;   ///< dotted key path, e.g. "cosim.step_ms" or "modules[1].module"
};

/// The kind of value a key holds.
enum class Kind { kBool, kInt, kDouble, kString, kEnum, kVec3, kMap, kList, kAny, kPath };

/// One key of a map schema.
struct Field {
  std::string key;                       ///< YAML key
  Kind kind = Kind::kDouble;             ///< value kind
  std::string doc;                       ///< one line for docs and --help
  std::optional<YAML::Node> default_value;  ///< written when absent; none = required
  std::optional<double> min;             ///< inclusive lower bound (numbers)
  std::optional<double> max;             ///< inclusive upper bound (numbers)
  std::vector<std::string> choices;      ///< allowed values (kEnum)
  std::shared_ptr<Schema> element;       ///< schema of the map (kMap) or of list elements (kList)
  /// kMap only: picks the schema from the map's own values (e.g. by its "module" key);
  /// returns null when the selector value is itself invalid (already reported).
  std::function<std::shared_ptr<Schema>(const YAML::Node&)> select;
};

/// A field of `kind` named `key` with no default (required), no bounds.
Field MakeField(std::string key, Kind kind, std::string doc);

/// The schema of one YAML map.
class Schema {
 public:
  /// Adds a key; returns the schema so declarations chain.
  Schema& Add(Field field);
  /// Convenience declarations. A default of std::nullopt makes the key required.
  Schema& Bool(std::string key, bool def, std::string doc);
  Schema& Int(std::string key, std::optional<long long> def, double min, double max, std::string doc);
  Schema& Double(std::string key, std::optional<double> def, double min, double max, std::string doc);
  Schema& String(std::string key, std::optional<std::string> def, std::string doc);
  Schema& Enum(std::string key, std::optional<std::string> def, std::vector<std::string> choices,
               std::string doc);
  Schema& Vec3(std::string key, std::optional<std::array<double, 3>> def, std::string doc);
  /// A file that must exist, relative to the scenario's folder; "" = none. Resolved to
  /// an absolute path, so that the resolved scenario works from any folder.
  Schema& Path(std::string key, std::string doc);
  /// A nested map, always present in the resolved scenario.
  Schema& Map(std::string key, std::shared_ptr<Schema> schema, std::string doc);
  /// A list of maps, each checked against `element`; absent means empty.
  Schema& List(std::string key, std::shared_ptr<Schema> element, std::string doc);

  /// Checks `node` (a map) and returns it with every default filled in. Errors are
  /// appended to `errors`; the returned node is meaningful only if none were added.
  YAML::Node Resolve(const YAML::Node& node, const Where& where, std::vector<std::string>& errors) const;

  /// The declared fields, in declaration order.
  const std::vector<Field>& fields() const { return fields_; }

 private:
  std::vector<Field> fields_;
};

}  // namespace swarmsim::scenario

namespace swarmsim::scenario {

/// The schema as Markdown: one table for the map at `path` and one per nested map.
std::string SchemaTables(const Schema& schema, const std::string& path);

}  // namespace swarmsim::scenario
