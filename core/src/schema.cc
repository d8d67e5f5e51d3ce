#include "swarmsim/core/schema.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include "swarmsim/core/check.h"
#include "swarmsim/core/text.h"

namespace swarmsim::params {

namespace {

std::string Join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

std::string Child(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// The key of item `i` of list `key`: "key[i]".
std::string Item(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

std::string FormatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string Range(const Field& field) {
  return "[" + FormatNumber(*field.min) + ", " + FormatNumber(*field.max) + "]";
}

std::string KindName(Kind kind) {
  switch (kind) {
    case Kind::kBool:
      return "true or false";
    case Kind::kInt:
      return "an integer";
    case Kind::kDouble:
      return "a number";
    case Kind::kString:
      return "a string";
    case Kind::kEnum:
      return "one of a fixed set of names";
    case Kind::kVec3:
      return "a list of 3 numbers";
    case Kind::kPoints:
      return "a list of [x, y, z] points";
    case Kind::kMap:
      return "a map";
    case Kind::kList:
      return "a list";
    case Kind::kAny:
      return "a value";
    case Kind::kPath:
      return "a file path";
  }
  return "a value";
}

std::string ShapeName(const YAML::Node& node) {
  if (node.IsMap()) return "map";
  if (node.IsSequence()) return "list";
  if (node.IsNull()) return "null";
  return "scalar";
}

class Checker {
 public:
  Checker(const Where& where, std::vector<std::string>& errors) : where_(where), errors_(errors) {}

  void Error(const YAML::Node& at, const std::string& key, const std::string& problem) {
    errors_.push_back(Location(where_.file, at) + ": " + key + ": " + problem);
  }

  // True if `value` is a list; else reports "expected <what>, got a <shape>".
  bool IsList(const YAML::Node& value, const std::string& key, const std::string& what) {
    if (value.IsSequence()) return true;
    Error(value, key, "expected " + what + ", got a " + ShapeName(value));
    return false;
  }

  YAML::Node Scalar(const Field& field, const YAML::Node& value, const std::string& key) {
    if (!value.IsScalar()) {
      Error(value, key, "expected " + KindName(field.kind) + ", got a " + ShapeName(value));
      return {};
    }
    const std::string& text = value.Scalar();
    switch (field.kind) {
      case Kind::kBool: {
        bool b;
        if (!YAML::convert<bool>::decode(value, b)) {
          Error(value, key, "expected true or false, got '" + text + "'");
          return {};
        }
        return YAML::Node(b);
      }
      case Kind::kInt: {
        long long v;
        if (!YAML::convert<long long>::decode(value, v)) {
          Error(value, key, "expected an integer, got '" + text + "'");
          return {};
        }
        if (!InRange(field, static_cast<double>(v), value, key)) return {};
        return YAML::Node(v);
      }
      case Kind::kDouble: {
        double v;
        if (!YAML::convert<double>::decode(value, v) || !std::isfinite(v)) {
          Error(value, key, "expected a number, got '" + text + "'");
          return {};
        }
        if (!InRange(field, v, value, key)) return {};
        return YAML::Node(ShortestText(v));
      }
      case Kind::kString:
        return YAML::Node(text);
      case Kind::kPath: {
        if (text.empty()) return YAML::Node(text);
        std::filesystem::path path(text);
        if (path.is_relative()) path = std::filesystem::path(where_.file).parent_path() / path;
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec)) {
          Error(value, key,
                "no such file '" + text + "' (relative paths start at the input file's folder)");
          return {};
        }
        return YAML::Node(std::filesystem::absolute(path).lexically_normal().string());
      }
      case Kind::kEnum: {
        for (const std::string& choice : field.choices) {
          if (choice == text) return YAML::Node(text);
        }
        std::string allowed;
        for (const std::string& choice : field.choices)
          allowed += (allowed.empty() ? "" : ", ") + choice;
        Error(value, key, "'" + text + "' is not one of: " + allowed);
        return {};
      }
      default:
        return {};
    }
  }

  bool InRange(const Field& field, double v, const YAML::Node& value, const std::string& key) {
    if ((field.min && v < *field.min) || (field.max && v > *field.max)) {
      Error(value, key, FormatNumber(v) + " is out of range " + Range(field));
      return false;
    }
    return true;
  }

  YAML::Node Vec3(const YAML::Node& value, const std::string& key) {
    if (!value.IsSequence() || value.size() != 3) {
      Error(value, key, "expected a list of 3 numbers [x, y, z]");
      return {};
    }
    YAML::Node out(YAML::NodeType::Sequence);
    out.SetStyle(YAML::EmitterStyle::Flow);
    for (const YAML::Node& item : value) {
      double v;
      if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v)) {
        Error(item, key,
              "expected a number, got '" + (item.IsScalar() ? item.Scalar() : "a list") + "'");
        return {};
      }
      out.push_back(ShortestText(v));
    }
    return out;
  }

 private:
  const Where& where_;
  std::vector<std::string>& errors_;
};

}  // namespace

ValidationError::ValidationError(std::vector<std::string> errors)
    : std::runtime_error(Join(errors)), errors_(std::move(errors)) {}

std::string Location(const std::string& file, const YAML::Node& node) {
  const int line = node.Mark().line;
  return file + ":" + (line >= 0 ? std::to_string(line + 1) : std::string("?"));
}

std::string ShortestText(double value) {
  char text[32];
  auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string UnitOfKey(const std::string& key) {
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {"_m", "m"},       {"_m2", "m^2"},         {"_km", "km"},     {"_s", "s"},
      {"_ms", "ms"},     {"_us", "us"},          {"_ns", "ns"},     {"_hz", "Hz"},
      {"_mps", "m/s"},   {"_mps2", "m/s^2"},     {"_deg", "deg"},   {"_rad", "rad"},
      {"_db", "dB"},     {"_dbm", "dBm"},        {"_dbi", "dBi"},   {"_mbps", "Mb/s"},
      {"_bytes", "B"},   {"_px", "px"},          {"_ah", "Ah"},     {"_v", "V"},
      {"_wh", "Wh"},     {"_kg", "kg"},          {"_per_m", "1/m"}, {"_per_m2", "1/m^2"},
      {"_grey", "grey"}, {"_packets", "packets"}};
  std::size_t best = 0;
  std::string unit;
  for (const auto& [suffix, name] : kSuffixes) {
    const std::size_t n = std::char_traits<char>::length(suffix);
    if (key.size() > n && n > best && key.compare(key.size() - n, n, suffix) == 0) {
      best = n;
      unit = name;
    }
  }
  return unit;
}

Field MakeField(std::string key, Kind kind, std::string doc) {
  Field f;
  f.unit =
      kind == Kind::kInt || kind == Kind::kDouble || kind == Kind::kVec3 || kind == Kind::kPoints
          ? UnitOfKey(key)
          : "";
  f.key = std::move(key);
  f.kind = kind;
  f.doc = std::move(doc);
  return f;
}

Schema& Schema::Add(Field field) {
  fields_.push_back(std::move(field));
  return *this;
}

const Field* Schema::Find(const std::string& key) const {
  for (const Field& f : fields_) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

void Schema::SetRequired(const std::string& key) {
  for (Field& f : fields_) {
    if (f.key == key) {
      f.default_value.reset();
      return;
    }
  }
  SWARMSIM_DEMAND_MSG(false, "no field '" + key + "'");
}

Schema& Schema::Bool(std::string key, bool def, std::string doc) {
  Field f = MakeField(std::move(key), Kind::kBool, std::move(doc));
  f.default_value = YAML::Node(def);
  return Add(std::move(f));
}

Schema& Schema::Int(std::string key, std::optional<long long> def, double min, double max,
                    std::string doc) {
  Field f = MakeField(std::move(key), Kind::kInt, std::move(doc));
  if (def) f.default_value = YAML::Node(*def);
  f.min = min;
  f.max = max;
  return Add(std::move(f));
}

Schema& Schema::Double(std::string key, std::optional<double> def, double min, double max,
                       std::string doc) {
  Field f = MakeField(std::move(key), Kind::kDouble, std::move(doc));
  if (def) f.default_value = YAML::Node(ShortestText(*def));
  f.min = min;
  f.max = max;
  return Add(std::move(f));
}

Schema& Schema::String(std::string key, std::optional<std::string> def, std::string doc) {
  Field f = MakeField(std::move(key), Kind::kString, std::move(doc));
  if (def) f.default_value = YAML::Node(*def);
  return Add(std::move(f));
}

Schema& Schema::Enum(std::string key, std::optional<std::string> def,
                     std::vector<std::string> choices, std::string doc) {
  Field f = MakeField(std::move(key), Kind::kEnum, std::move(doc));
  if (def) f.default_value = YAML::Node(*def);
  f.choices = std::move(choices);
  return Add(std::move(f));
}

Schema& Schema::Vec3(std::string key, std::optional<std::array<double, 3>> def, std::string doc) {
  Field f = MakeField(std::move(key), Kind::kVec3, std::move(doc));
  if (def) {
    YAML::Node v(YAML::NodeType::Sequence);
    v.SetStyle(YAML::EmitterStyle::Flow);
    for (double x : *def) v.push_back(ShortestText(x));
    f.default_value = v;
  }
  return Add(std::move(f));
}

Schema& Schema::Path(std::string key, std::string doc) {
  Field f = MakeField(std::move(key), Kind::kPath, std::move(doc));
  f.default_value = YAML::Node(std::string());
  return Add(std::move(f));
}

Schema& Schema::Map(std::string key, std::shared_ptr<const Schema> schema, std::string doc) {
  Field f = MakeField(std::move(key), Kind::kMap, std::move(doc));
  f.element = std::move(schema);
  f.default_value = YAML::Node(YAML::NodeType::Map);
  return Add(std::move(f));
}

Schema& Schema::List(std::string key, std::shared_ptr<const Schema> element, std::string doc) {
  Field f = MakeField(std::move(key), Kind::kList, std::move(doc));
  f.element = std::move(element);
  f.default_value = YAML::Node(YAML::NodeType::Sequence);
  return Add(std::move(f));
}

YAML::Node Schema::Resolve(const YAML::Node& node, const Where& where,
                           std::vector<std::string>& errors) const {
  Checker check(where, errors);
  YAML::Node out(YAML::NodeType::Map);
  if (!node.IsMap() && !node.IsNull()) {
    check.Error(node, where.key.empty() ? "(top level)" : where.key,
                "expected a map, got a " + ShapeName(node));
    return out;
  }
  if (node.IsMap()) {
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (Find(key) == nullptr) {
        std::string allowed;
        for (const Field& f : fields_) allowed += (allowed.empty() ? "" : ", ") + f.key;
        if (IsPlainKey(key)) {
          check.Error(entry.first, Child(where.key, key), "unknown key (allowed: " + allowed + ")");
        } else {  // a key that cannot stand in the message's KEY place is quoted
          check.Error(entry.first, where.key.empty() ? "(top level)" : where.key,
                      "unknown key '" + Excerpt(key) + "' (allowed: " + allowed + ")");
        }
      }
    }
  }
  for (const Field& field : fields_) {
    const std::string key = Child(where.key, field.key);
    YAML::Node value;
    if (node.IsMap() && node[field.key] && !node[field.key].IsNull()) {
      value = node[field.key];
    } else if (field.default_value) {
      value = YAML::Clone(*field.default_value);
    } else {
      check.Error(node, key, "missing (required)");
      continue;
    }
    switch (field.kind) {
      case Kind::kMap: {
        std::shared_ptr<const Schema> schema = field.select ? field.select(value) : field.element;
        if (schema) out[field.key] = schema->Resolve(value, {where.file, key}, errors);
        break;
      }
      case Kind::kList: {
        if (!check.IsList(value, key, "a list")) break;
        YAML::Node list(YAML::NodeType::Sequence);
        for (std::size_t i = 0; i < value.size(); ++i) {
          std::shared_ptr<const Schema> schema =
              field.select ? field.select(value[i]) : field.element;
          if (schema) list.push_back(schema->Resolve(value[i], {where.file, Item(key, i)}, errors));
        }
        out[field.key] = list;
        break;
      }
      case Kind::kVec3:
        out[field.key] = check.Vec3(value, key);
        break;
      case Kind::kPoints: {
        if (!check.IsList(value, key, "a list of [x, y, z] points")) break;
        YAML::Node list(YAML::NodeType::Sequence);
        for (std::size_t i = 0; i < value.size(); ++i)
          list.push_back(check.Vec3(value[i], Item(key, i)));
        out[field.key] = list;
        break;
      }
      case Kind::kAny:
        out[field.key] = YAML::Clone(value);
        break;
      default:
        out[field.key] = check.Scalar(field, value, key);
        break;
    }
  }
  return out;
}

namespace {

// yaml-cpp's limit on nesting (YAML::DeepRecursion, depthguard.h).
constexpr int kMaxYamlDepth = 2000;
// The largest scenario file read [bytes]: a file that cannot be a scenario.
constexpr std::uintmax_t kMaxYamlBytes = 64ull << 20;

// Adds `path:line: key: duplicate key (first at line N)` for every key a map of `node`
// (at `key`) has twice; yaml-cpp keeps both, and a lookup would find only the first.
void FindDuplicateKeys(const YAML::Node& node, const std::string& path, const std::string& key,
                       std::vector<std::string>& errors) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      FindDuplicateKeys(node[i], path, Item(key, i), errors);
  } else if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (const auto& pair : node) {
      const std::string name = pair.first.IsScalar() ? pair.first.Scalar() : "";
      const int line = pair.first.Mark().line + 1;
      if (pair.first.IsScalar() && !first_line.emplace(name, line).second) {
        errors.push_back(path + ":" + std::to_string(line) + ": " + Child(key, name) +
                         ": duplicate key (first at line " + std::to_string(first_line[name]) +
                         ")");
      }
      FindDuplicateKeys(pair.second, path, Child(key, name), errors);
    }
  }
}

// Records where each document of a YAML text starts, and nothing else.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;  // one per document, in order

  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The text's one document; ValidationError for a second one. yaml-cpp's LoadAll never
// returns on a ',' outside brackets where a document starts: each call finds another
// empty document at the same place (and memory grows without end). So a "second
// document" that does not open with `---` (or a directive) is refused as what it is.
YAML::Node OneDocument(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
  }
  if (starts.marks.size() < 2) return starts.marks.empty() ? YAML::Node() : YAML::Load(text);
  const YAML::Mark& second = starts.marks[1];
  const std::string line = second.is_null() ? "?" : std::to_string(second.line + 1);
  const auto at = static_cast<std::size_t>(std::max(second.pos, 0));
  const std::string_view rest = at < text.size() ? std::string_view(text).substr(at) : "";
  if (rest.starts_with("---") || rest.starts_with("%")) {
    throw ValidationError(
        {path + ":" + line + ": (syntax): a second YAML document (a scenario file holds one)"});
  }
  const std::string what = rest.empty() ? "the end" : "'" + std::string(rest.substr(0, 1)) + "'";
  throw ValidationError({path + ":" + line + ": (syntax): " + what +
                         " where a value starts (a list or map entry outside [ ] or { })"});
}

}  // namespace

YAML::Node ParseYaml(const std::string& text, const std::string& path) {
  YAML::Node document;
  try {
    document = OneDocument(text, path);
  } catch (const YAML::DeepRecursion& e) {
    throw ValidationError({path + ":" + std::to_string(e.mark.line + 1) +
                           ": (syntax): nesting deeper than " + std::to_string(kMaxYamlDepth) +
                           " levels"});
  } catch (const YAML::Exception& e) {
    throw ValidationError({path + ":" + std::to_string(e.mark.line + 1) + ": (syntax): " + e.msg});
  }
  std::vector<std::string> errors;
  FindDuplicateKeys(document, path, "", errors);
  if (!errors.empty()) throw ValidationError(std::move(errors));
  return document;
}

YAML::Node LoadYamlFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ValidationError({path + ": cannot open the file (not a regular file)"});
  }
  if (const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
      !ec && bytes > kMaxYamlBytes) {
    throw ValidationError({path + ": cannot read the file: " + std::to_string(bytes) +
                           " bytes, more than the " + std::to_string(kMaxYamlBytes >> 20) +
                           " MiB a scenario may have"});
  }
  std::ifstream in(path);
  if (!in) throw ValidationError({path + ": cannot open the file"});
  std::stringstream text;
  text << in.rdbuf();
  return ParseYaml(text.str(), path);
}

}  // namespace swarmsim::params
