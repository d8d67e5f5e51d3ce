// The schema as documentation: Markdown tables (docs/scenario.md) and JSON
// (`swarmsim schema --json`, read by the Python package).
#include <sstream>

#include "swarmsim/core/schema.h"

namespace swarmsim::params {

namespace {

std::string DefaultText(const Field& f) {
  if (!f.default_value) return "required";
  if (f.kind == Kind::kMap || f.kind == Kind::kList || f.kind == Kind::kAny) return "";
  if (f.kind == Kind::kPoints) return "`[]`";
  if (f.kind == Kind::kDouble) return "`" + ShortestText(f.default_value->as<double>()) + "`";
  if (f.kind == Kind::kVec3) {
    std::string text;
    for (const YAML::Node& x : *f.default_value)
      text += (text.empty() ? "" : ", ") + ShortestText(x.as<double>());
    return "`[" + text + "]`";
  }
  YAML::Emitter out;
  out << YAML::Flow << *f.default_value;
  std::string text = out.c_str();
  return text.empty() ? "\"\"" : "`" + text + "`";
}

std::string AllowedText(const Field& f) {
  if (f.kind == Kind::kEnum) {
    std::string text;
    for (const std::string& c : f.choices) text += (text.empty() ? "" : ", ") + ("`" + c + "`");
    return text;
  }
  if (f.min && f.max) {
    std::ostringstream out;
    out << "[" << *f.min << ", " << *f.max << "]";
    return out.str();
  }
  switch (f.kind) {
    case Kind::kBool:
      return "true, false";
    case Kind::kString:
      return "text";
    case Kind::kPath:
      return "file path, or \"\"";
    case Kind::kVec3:
      return "[x, y, z]";
    case Kind::kPoints:
      return "[[x, y, z], ...]";
    case Kind::kMap:
      return "map, below";
    case Kind::kList:
      return "list, below";
    default:
      return "";
  }
}

void Table(const Schema& schema, const std::string& path, std::ostringstream& out) {
  out << "\n### `" << (path.empty() ? "(top level)" : path)
      << "`\n\n| key | default | allowed | unit | meaning |\n|---|---|---|---|---|\n";
  for (const Field& f : schema.fields()) {
    out << "| `" << f.key << "` | " << DefaultText(f) << " | " << AllowedText(f) << " | " << f.unit
        << " | " << f.doc << " |\n";
  }
  for (const Field& f : schema.fields()) {
    if ((f.kind == Kind::kMap || f.kind == Kind::kList) && f.element) {
      Table(*f.element, path.empty() ? f.key : path + "." + f.key, out);
    }
  }
}

const char* KindKey(Kind kind) {
  switch (kind) {
    case Kind::kBool:
      return "bool";
    case Kind::kInt:
      return "int";
    case Kind::kDouble:
      return "number";
    case Kind::kString:
      return "string";
    case Kind::kEnum:
      return "enum";
    case Kind::kVec3:
      return "vec3";
    case Kind::kPoints:
      return "points";
    case Kind::kMap:
      return "map";
    case Kind::kList:
      return "list";
    case Kind::kAny:
      return "any";
    case Kind::kPath:
      return "path";
  }
  return "any";
}

nlohmann::json NodeJson(const YAML::Node& node, Kind kind) {
  switch (kind) {
    case Kind::kBool:
      return node.as<bool>();
    case Kind::kInt:
      return node.as<long long>();
    case Kind::kDouble:
      return node.as<double>();
    case Kind::kVec3: {
      nlohmann::json v = nlohmann::json::array();
      for (const YAML::Node& x : node) v.push_back(x.as<double>());
      return v;
    }
    case Kind::kString:
    case Kind::kEnum:
    case Kind::kPath:
      return node.as<std::string>();
    default:
      return nullptr;
  }
}

}  // namespace

std::string SchemaTables(const Schema& schema, const std::string& path) {
  std::ostringstream out;
  Table(schema, path, out);
  return out.str();
}

nlohmann::json SchemaJson(const Schema& schema) {
  nlohmann::json fields = nlohmann::json::array();
  for (const Field& f : schema.fields()) {
    nlohmann::json j = {{"key", f.key}, {"kind", KindKey(f.kind)}, {"doc", f.doc}};
    if (!f.unit.empty()) j["unit"] = f.unit;
    j["required"] = !f.default_value.has_value();
    if (f.default_value && f.kind != Kind::kMap && f.kind != Kind::kList && f.kind != Kind::kAny &&
        f.kind != Kind::kPoints)
      j["default"] = NodeJson(*f.default_value, f.kind);
    if (f.min) j["min"] = *f.min;
    if (f.max) j["max"] = *f.max;
    if (!f.choices.empty()) j["choices"] = f.choices;
    if (f.element) j["element"] = SchemaJson(*f.element);
    fields.push_back(std::move(j));
  }
  return {{"fields", std::move(fields)}};
}

}  // namespace swarmsim::params
