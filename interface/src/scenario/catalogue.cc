#include "swarmsim/scenario/catalogue.h"

#include <fstream>
#include <set>
#include <sstream>

namespace swarmsim::scenario {

namespace {

// The written node at dotted key `key` ("a.b[2].c"), or the nearest written parent;
// `found` (if not null) says which.
YAML::Node WrittenAt(const YAML::Node& root, const std::string& key, bool* found = nullptr) {
  if (found) *found = false;
  YAML::Node at = root;
  std::size_t i = 0;
  while (i < key.size()) {
    std::size_t end = key.find_first_of(".[", i);
    if (end == std::string::npos) end = key.size();
    const std::string name = key.substr(i, end - i);
    // Rebind with reset: assigning a node (`at = child`, or twice to one `next`) would
    // overwrite the written node it refers to with the child.
    if (!name.empty()) {
      if (!at.IsMap() || !at[name]) return at;
      at.reset(at[name]);
    }
    i = end;
    if (i < key.size() && key[i] == '[') {
      const std::size_t close = key.find(']', i);
      const std::size_t index = std::stoul(key.substr(i + 1, close - i - 1));
      if (!at.IsSequence() || index >= at.size()) return at;
      at.reset(at[index]);
      i = close + 1;
    }
    if (i < key.size() && key[i] == '.') ++i;
  }
  if (found) *found = true;
  return at;
}

// Why `name` cannot be a file name in the output folder ("" if it can): letters,
// digits, '_', '-' and '.', not starting with '.' (no "..", no hidden files, no path).
std::string FileNameProblem(const std::string& name) {
  const char* allowed = "use letters, digits, '_', '-' and '.', not starting with '.'";
  if (name.empty() || name.front() == '.') return allowed;
  for (const char c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '-' || c == '.';
    if (!plain) return allowed;
  }
  return "";
}

}  // namespace

void CheckContext::Error(const std::string& key, const std::string& problem) {
  errors_.push_back(params::Location(path_, WrittenAt(written_, key)) + ": " + key + ": " +
                    problem);
}

bool CheckContext::Written(const std::string& key) const {
  bool found = false;
  WrittenAt(written_, key, &found);
  return found;
}

void CheckContext::Warning(const std::string& key, const std::string& risk) {
  warnings_.push_back(params::Location(path_, WrittenAt(written_, key)) + ": " + key +
                      ": warning: " + risk);
}

std::vector<std::string> AcceptedCommands(const ModuleDescriptor& descriptor,
                                          const YAML::Node& scenario, const YAML::Node& entry) {
  std::vector<std::string> names;
  for (const CommandSpec& c : descriptor.commands) {
    if (!c.refusal || c.refusal(scenario, entry).empty()) names.push_back(c.name);
  }
  return names;
}

namespace {

std::string Joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

}  // namespace

std::string CommandRefusal(const Catalogue& catalogue, const YAML::Node& scenario,
                           const std::string& module, const std::string& command) {
  std::set<std::string> known;
  std::vector<std::string> takers;  // module kinds that take `command`
  for (const ModuleDescriptor& d : catalogue.modules()) {
    for (const CommandSpec& c : d.commands) {
      known.insert(c.name);
      if (c.name == command) takers.push_back(d.name);
    }
  }
  if (known.count(command) == 0) {
    return "unknown command '" + command +
           "', allowed: " + Joined(std::vector<std::string>(known.begin(), known.end()));
  }
  std::vector<std::string> names;
  const YAML::Node modules = scenario["modules"];
  std::size_t index = modules.size();  // of the module named `module`
  for (std::size_t i = 0; i < modules.size(); ++i) {
    const YAML::Node m = modules[i];
    names.push_back(m["name"] ? m["name"].as<std::string>() : m["module"].as<std::string>());
    if (names.back() == module && index == modules.size()) index = i;
  }
  if (index == modules.size()) {
    return "no module named '" + module + "' in the scenario, modules: " + Joined(names);
  }
  const YAML::Node entry = modules[index];
  const std::string kind = entry["module"].as<std::string>();
  const std::string cannot = "module '" + module + "' cannot take '" + command + "': ";
  const ModuleDescriptor* d = catalogue.Module(kind);
  const CommandSpec* spec = nullptr;
  if (d != nullptr) {
    for (const CommandSpec& c : d->commands) {
      if (c.name == command) spec = &c;
    }
  }
  if (spec == nullptr) {
    return cannot + "module: " + kind + " takes no '" + command +
           "'; modules that do: " + Joined(takers);
  }
  const std::string reason = spec->refusal ? spec->refusal(scenario, entry) : "";
  return reason.empty() ? "" : cannot + reason;
}

Catalogue& Catalogue::AddKeys(const std::shared_ptr<const params::Schema>& schema) {
  for (const params::Field& f : schema->fields()) root_.Add(f);
  Rebuild();
  return *this;
}

Catalogue& Catalogue::AddSection(std::string key, std::shared_ptr<const params::Schema> schema,
                                 std::string doc) {
  root_.Map(std::move(key), std::move(schema), std::move(doc));
  Rebuild();
  return *this;
}

Catalogue& Catalogue::AddList(std::string key, std::shared_ptr<const params::Schema> element,
                              std::string doc) {
  root_.List(std::move(key), std::move(element), std::move(doc));
  Rebuild();
  return *this;
}

Catalogue& Catalogue::AddModule(ModuleDescriptor module) {
  modules_.push_back(std::move(module));
  Rebuild();
  return *this;
}

Catalogue& Catalogue::AddCheck(ScenarioHook check) {
  checks_.push_back(std::move(check));
  return *this;
}

Catalogue& Catalogue::AddResolver(ScenarioHook resolver) {
  resolvers_.push_back(std::move(resolver));
  return *this;
}

const ModuleDescriptor* Catalogue::Module(const std::string& name) const {
  for (const ModuleDescriptor& m : modules_) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::shared_ptr<const params::Schema> Catalogue::ModuleEntry(const std::string& name) const {
  std::vector<std::string> names;
  for (const ModuleDescriptor& m : modules_) names.push_back(m.name);
  auto s = std::make_shared<params::Schema>();
  s->Enum("module", std::nullopt, names, "algorithm module")
      .String("name", name,
              "participant name in logs and run.json, and its log file logs/NAME.log: letters, "
              "digits, `_`, `-` and `.`, not starting with `.` (default: the module)");
  const ModuleDescriptor* m = Module(name);
  if (m != nullptr) {
    s->Map("params", m->params, "module parameters");
  } else {
    // The module itself is wrong (reported); its parameters cannot be checked.
    params::Field f = params::MakeField("params", params::Kind::kAny, "module parameters");
    f.default_value = YAML::Node(YAML::NodeType::Map);
    s->Add(std::move(f));
  }
  return s;
}

void Catalogue::Rebuild() {
  full_ = root_;
  params::Field modules =
      params::MakeField("modules", params::Kind::kList, "algorithm modules, one participant each");
  modules.default_value = YAML::Node(YAML::NodeType::Sequence);
  modules.select = [this](const YAML::Node& entry) {
    std::string name;
    if (entry.IsMap() && entry["module"] && entry["module"].IsScalar())
      name = entry["module"].Scalar();
    return ModuleEntry(name);
  };
  full_.Add(std::move(modules));
}

const params::Schema& Catalogue::schema() const { return full_; }

Scenario Catalogue::Resolve(const YAML::Node& root, const std::string& path) const {
  std::vector<std::string> errors;
  Scenario s{path, full_.Resolve(root, {path, ""}, errors), {}};
  if (!errors.empty()) throw ScenarioError(std::move(errors));
  CheckContext context(*this, path, root, s.resolved, errors, s.warnings);
  // Module names become file names (logs/<name>.log): plain names, unique, and never
  // those of the engine or the channel.
  std::set<std::string> names;
  const YAML::Node modules = s.resolved["modules"];
  for (std::size_t i = 0; i < modules.size(); ++i) {
    const std::string name = modules[i]["name"].as<std::string>();
    if (const std::string problem = FileNameProblem(name); !problem.empty()) {
      context.Error(
          "modules[" + std::to_string(i) + "].name",
          std::string("'").append(name).append("' is not a valid name: ").append(problem));
    } else if (name == "engine" || name == "netsim" || !names.insert(name).second) {
      context.Error("modules[" + std::to_string(i) + "].name",
                    "'" + name + "' is already taken; give each module a unique name");
    }
  }
  for (const ScenarioHook& check : checks_) {
    if (!context.failed()) check(context);
  }
  for (std::size_t i = 0; i < modules.size() && !context.failed(); ++i) {
    const ModuleDescriptor* m = Module(modules[i]["module"].as<std::string>());
    if (m != nullptr && m->check) m->check(context, static_cast<int>(i));
  }
  for (const ScenarioHook& resolver : resolvers_) {
    if (!context.failed()) resolver(context);
  }
  if (!errors.empty()) throw ScenarioError(std::move(errors));
  return s;
}

Scenario Catalogue::Load(const std::string& path) const {
  return Resolve(params::LoadYamlFile(path), path);
}

Scenario Catalogue::Load(const std::string& path, const std::vector<Override>& overrides) const {
  const YAML::Node written = params::LoadYamlFile(path);
  if (overrides.empty()) return Resolve(written, path);
  try {
    return Resolve(ApplyOverrides(written, overrides), path);
  } catch (const ScenarioError& e) {
    throw ScenarioError(NameOverrides(e.errors(), path, overrides));
  }
}

Scenario Catalogue::LoadFromString(const std::string& text, const std::string& path) const {
  return Resolve(params::ParseYaml(text, path), path);
}

std::string Catalogue::Markdown() const {
  std::string text =
      "# Scenario reference\n\n"
      "A scenario is a YAML file. Every key is optional unless marked required; `swarmsim "
      "validate`\n"
      "rejects unknown keys, wrong types and out-of-range values with `file:line: key: "
      "problem`, and\n"
      "`swarmsim run` writes the scenario with every default filled in to "
      "`scenario.resolved.yaml`.\n"
      "Units are in the key names (`_m`, `_s`, `_ms`, `_hz`, `_mps`, ...) and in the unit "
      "column;\npositions are local ENU metres from the origin.\n\n"
      "This page is generated by `swarmsim schema` (a test checks that it is current).\n";
  text += params::SchemaTables(root_, "");
  for (const ModuleDescriptor& m : modules_) {
    text += "\n## Module `" + m.name + "`\n\n" + m.doc + "\n";
    if (!m.commands.empty()) {
      text += "\nBus commands it takes (`swarm_command_t`):\n\n";
      for (const CommandSpec& c : m.commands) text += "- `" + c.name + "`: " + c.doc + "\n";
    }
    text += params::SchemaTables(*ModuleEntry(m.name), "modules[] (module: " + m.name + ")");
  }
  return text;
}

nlohmann::json Catalogue::Json() const {
  static const char* kKinds[] = {"count", "time", "rate", "value", "host"};
  nlohmann::json modules = nlohmann::json::array();
  for (const ModuleDescriptor& m : modules_) {
    nlohmann::json commands = nlohmann::json::array();
    for (const CommandSpec& c : m.commands) commands.push_back({{"name", c.name}, {"doc", c.doc}});
    nlohmann::json metrics = nlohmann::json::array();
    for (const MetricSpec& k : m.metrics)
      metrics.push_back(
          {{"key", k.key}, {"kind", kKinds[static_cast<int>(k.kind)]}, {"doc", k.doc}});
    modules.push_back({{"name", m.name},
                       {"program", m.program},
                       {"doc", m.doc},
                       {"params", params::SchemaJson(*m.params)},
                       {"commands", commands},
                       {"sends_commands", m.sends_commands},
                       {"metrics", metrics}});
  }
  return {{"schema", params::SchemaJson(root_)}, {"modules", modules}};
}

}  // namespace swarmsim::scenario
