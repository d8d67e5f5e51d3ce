#include <charconv>
#include <sstream>

#include "swarmsim/scenario/schema.h"

namespace swarmsim::scenario {

namespace {

std::string Shortest(double value) {
  char text[32];
  auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string Default(const Field& f) {
  if (!f.default_value) return "required";
  if (f.kind == Kind::kMap || f.kind == Kind::kList || f.kind == Kind::kAny) return "";
  if (f.kind == Kind::kDouble) return "`" + Shortest(f.default_value->as<double>()) + "`";
  if (f.kind == Kind::kVec3) {
    std::string text;
    for (const YAML::Node& x : *f.default_value) text += (text.empty() ? "" : ", ") + Shortest(x.as<double>());
    return "`[" + text + "]`";
  }
  YAML::Emitter out;
  out << YAML::Flow << *f.default_value;
  std::string text = out.c_str();
  return text.empty() ? "\"\"" : "`" + text + "`";
}

std::string Allowed(const Field& f) {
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
    case Kind::kBool: return "true, false";
    case Kind::kString: return "text";
    case Kind::kPath: return "file path, or \"\"";
    case Kind::kVec3: return "[x, y, z]";
    case Kind::kMap: return "map, below";
    case Kind::kList: return "list, below";
    default: return "";
  }
}

void Table(const Schema& schema, const std::string& path, std::ostringstream& out) {
  out << "\n### `" << (path.empty() ? "(top level)" : path) << "`\n\n| key | default | allowed | meaning |\n|---|---|---|---|\n";
  for (const Field& f : schema.fields()) {
    out << "| `" << f.key << "` | " << Default(f) << " | " << Allowed(f) << " | " << f.doc << " |\n";
  }
  for (const Field& f : schema.fields()) {
    if ((f.kind == Kind::kMap || f.kind == Kind::kList) && f.element) {
      Table(*f.element, path.empty() ? f.key : path + "." + f.key, out);
    }
  }
}

}  // namespace

std::string SchemaTables(const Schema& schema, const std::string& path) {
  std::ostringstream out;
  Table(schema, path, out);
  return out.str();
}

}  // namespace swarmsim::scenario
