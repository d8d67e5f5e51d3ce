#include "swarmsim/cli/run_metrics.h"

#include <functional>
#include <initializer_list>
#include <sstream>

#include "swarmsim/core/schema.h"

namespace swarmsim::cli {

namespace {

using scenario::MetricKind;

// Calls `visit(path, leaf)` for every number under `node`, depth first, in key order.
void ForEachNumber(const nlohmann::json& node, const std::string& path,
                   const std::function<void(const std::string&, const nlohmann::json&)>& visit) {
  const auto child = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (node.is_object()) {
    for (const auto& [key, value] : node.items()) ForEachNumber(value, child(key), visit);
  } else if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      ForEachNumber(node[i], child(std::to_string(i)), visit);
  } else if (node.is_number()) {
    visit(path, node);
  }
}

std::vector<std::string> Segments(const std::string& dotted) {
  std::vector<std::string> parts;
  std::istringstream in(dotted);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  return parts;
}

bool IsIndex(const std::string& segment) {
  return !segment.empty() && segment.find_first_not_of("0123456789") == std::string::npos;
}

// How many segments of `path` the declared key `key` ("agents[].sent") covers; 0 if
// `path` does not start with it.
std::size_t Covered(const std::string& key, const std::vector<std::string>& path) {
  std::vector<std::string> declared;
  for (const std::string& part : Segments(key)) {
    if (part.size() > 2 && part.ends_with("[]")) {
      declared.push_back(part.substr(0, part.size() - 2));
      declared.push_back("[]");
    } else {
      declared.push_back(part);
    }
  }
  if (declared.size() > path.size()) return 0;
  for (std::size_t i = 0; i < declared.size(); ++i) {
    if (declared[i] == "[]" ? !IsIndex(path[i]) : declared[i] != path[i]) return 0;
  }
  return declared.size();
}

// Units of a time suffix in one second (0: the suffix is no time unit).
double UnitsPerSecond(const std::string& name) {
  const std::string unit = params::UnitOfKey(name);
  if (unit == "s") return 1;
  if (unit == "ms") return 1e3;
  if (unit == "us") return 1e6;
  if (unit == "ns") return 1e9;
  return 0;
}

// True if one of the words of `name` (split at '_') is in `words`.
bool HasWord(const std::string& name, std::initializer_list<const char*> words) {
  std::istringstream parts(name);
  for (std::string part; std::getline(parts, part, '_');) {
    for (const char* w : words) {
      if (part == w) return true;
    }
  }
  return false;
}

}  // namespace

std::map<std::string, double> NumericLeaves(const nlohmann::json& metrics) {
  std::map<std::string, double> leaves;
  ForEachNumber(metrics, "", [&](const std::string& path, const nlohmann::json& leaf) {
    leaves[path] = leaf.get<double>();
  });
  return leaves;
}

MetricClasses::MetricClasses(const scenario::Scenario& scenario,
                             const scenario::Catalogue& catalogue) {
  for (const YAML::Node& entry : scenario.resolved["modules"]) {
    modules_[entry["name"].as<std::string>()] = catalogue.Module(entry["module"].as<std::string>());
  }
}

MetricClass MetricClasses::Of(const std::string& path, const nlohmann::json& leaf) const {
  const std::vector<std::string> segments = Segments(path);
  // The metric's name: its last segment that is not an index.
  std::string name;
  for (const std::string& s : segments) {
    if (!IsIndex(s)) name = s;
  }
  const double units_per_s = UnitsPerSecond(name);
  const auto module = segments.empty() ? modules_.end() : modules_.find(segments[0]);
  if (module != modules_.end() && module->second != nullptr) {
    const std::vector<std::string> rest(segments.begin() + 1, segments.end());
    const scenario::MetricSpec* best = nullptr;
    std::size_t best_covered = 0;
    for (const scenario::MetricSpec& spec : module->second->metrics) {
      const std::size_t covered = Covered(spec.key, rest);
      if (covered > best_covered) {
        best = &spec;
        best_covered = covered;
      }
    }
    if (best != nullptr) {
      return {.kind = best->kind,
              .units_per_s = best->kind == MetricKind::kTime && units_per_s > 0 ? units_per_s : 1};
    }
  }
  if (HasWord(name, {"cpu", "wall"})) return {.kind = MetricKind::kHost};
  if (units_per_s > 0) return {.kind = MetricKind::kTime, .units_per_s = units_per_s};
  if (HasWord(name, {"ratio", "rate", "fraction", "share"})) return {.kind = MetricKind::kRate};
  return {.kind = leaf.is_number_integer() ? MetricKind::kCount : MetricKind::kValue};
}

void ScenarioRuns::Add(const nlohmann::json& run_metrics, const MetricClasses& classes) {
  ++runs;
  ForEachNumber(run_metrics, "", [&](const std::string& path, const nlohmann::json& leaf) {
    auto [it, added] = metrics.try_emplace(path);
    if (added) it->second.metric = classes.Of(path, leaf);
    if (it->second.metric.kind == MetricKind::kHost) {
      metrics.erase(it);
      return;
    }
    it->second.values.push_back(leaf.get<double>());
  });
}

}  // namespace swarmsim::cli
