// A declarative schema for YAML input: keys with kinds, defaults, ranges, units
// and documentation. Resolve() checks a YAML map against it, reporting
// `file:line: key: problem` for every unknown key, wrong type or out-of-range
// value, and writes every default out, so that a resolved file holds the whole
// truth. The scenario, the standalone channel's configuration and every
// component's parameters are checked by this one validator; components declare
// their parameters with params::Table (params.h), which builds the schema.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmsim::params {

/// Invalid input. what() holds one `file:line: key: problem` line per error.
class ValidationError : public std::runtime_error {
 public:
  explicit ValidationError(std::vector<std::string> errors);
  /// The error lines, in input order.
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

class Schema;

/// Where a value sits, for error messages.
struct Where {
  std::string file;  ///< input file path
  std::string key;   ///< dotted key path, e.g. "cosim.step_ms" or "modules[1].module"
};

/// The kind of value a key holds.
enum class Kind {
  kBool,
  kInt,
  kDouble,
  kString,
  kEnum,
  kVec3,    ///< [x, y, z]
  kPoints,  ///< a list of [x, y, z]
  kMap,
  kList,
  kAny,
  kPath,
};

/// One key of a map schema.
struct Field {
  std::string key;                          ///< YAML key
  Kind kind = Kind::kDouble;                ///< value kind
  std::string doc;                          ///< one line for docs and --help
  std::string unit;                         ///< unit of numbers, from the key's suffix ("" = none)
  std::optional<YAML::Node> default_value;  ///< written when absent; none = required
  std::optional<double> min;                ///< inclusive lower bound (numbers)
  std::optional<double> max;                ///< inclusive upper bound (numbers)
  std::vector<std::string> choices;         ///< allowed values (kEnum)
  std::shared_ptr<const Schema> element;  ///< schema of the map (kMap) or of list elements (kList)
  /// kMap/kList: picks the element schema from the value itself (e.g. by its "module"
  /// key); returns null when the selector value is itself invalid (already reported).
  std::function<std::shared_ptr<const Schema>(const YAML::Node&)> select;
};

/// A field of `kind` named `key`, with no default (required) and no bounds; its unit
/// comes from the key (UnitOfKey).
Field MakeField(std::string key, Kind kind, std::string doc);

/// The unit a key's suffix names: "_m" -> "m", "_ms" -> "ms", "_mps" -> "m/s",
/// "_deg" -> "deg", "_dbm" -> "dBm", ...; "" when the suffix is no unit.
std::string UnitOfKey(const std::string& key);

/// The text that reads back as exactly `value`, as short as possible ("0.1", "1e-06").
std::string ShortestText(double value);

/// The schema of one YAML map.
class Schema {
 public:
  /// Adds a key; returns the schema so declarations chain.
  Schema& Add(Field field);
  /// Convenience declarations. A default of std::nullopt makes the key required.
  Schema& Bool(std::string key, bool def, std::string doc);
  Schema& Int(std::string key, std::optional<long long> def, double min, double max,
              std::string doc);
  Schema& Double(std::string key, std::optional<double> def, double min, double max,
                 std::string doc);
  Schema& String(std::string key, std::optional<std::string> def, std::string doc);
  Schema& Enum(std::string key, std::optional<std::string> def, std::vector<std::string> choices,
               std::string doc);
  /// A point [x, y, z].
  Schema& Vec3(std::string key, std::optional<std::array<double, 3>> def, std::string doc);
  /// A file that must exist, relative to the input's folder; "" = none. Resolved to an
  /// absolute path, so that the resolved file works from any folder.
  Schema& Path(std::string key, std::string doc);
  /// A nested map, always present in the resolved output.
  Schema& Map(std::string key, std::shared_ptr<const Schema> schema, std::string doc);
  /// A list of maps, each checked against `element`; absent means empty.
  Schema& List(std::string key, std::shared_ptr<const Schema> element, std::string doc);

  /// Checks `node` (a map) and returns it with every default filled in. Errors are
  /// appended to `errors`; the returned node is meaningful only if none were added.
  YAML::Node Resolve(const YAML::Node& node, const Where& where,
                     std::vector<std::string>& errors) const;

  /// The declared fields, in declaration order.
  const std::vector<Field>& fields() const { return fields_; }
  /// The field `key`, or null.
  const Field* Find(const std::string& key) const;
  /// Removes the default of field `key` (it becomes required); the key must exist.
  void SetRequired(const std::string& key);

 private:
  std::vector<Field> fields_;
};

/// The schema as Markdown: one table for the map at `path` and one per nested map.
std::string SchemaTables(const Schema& schema, const std::string& path);

/// The schema as JSON: {"fields": [{"key", "kind", "doc", "unit", "default", "min",
/// "max", "choices", "element"}, ...]} (absent members are omitted).
nlohmann::json SchemaJson(const Schema& schema);

/// Reads YAML text as if it were the file `path`: one document, no duplicate keys.
/// Throws ValidationError `path:line: (syntax): problem`.
YAML::Node ParseYaml(const std::string& text, const std::string& path);

/// Reads the YAML file `path` (a regular file). Throws ValidationError with one line
/// when it cannot be read or parsed.
YAML::Node LoadYamlFile(const std::string& path);

/// `file:line` of `node` (line "?" when the node has no mark).
std::string Location(const std::string& file, const YAML::Node& node);

}  // namespace swarmsim::params
