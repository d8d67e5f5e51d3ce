#include "swarmsim/cli/baseline_file.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "swarmsim/core/schema.h"

namespace swarmsim::cli {

namespace {

// `text` as a JSON string, quotes and escapes included.
std::string Quoted(const std::string& text) { return nlohmann::json(text).dump(); }

std::string Number(double value) { return params::ShortestText(value); }

// What `node` is, for "expected ..., got ..." messages.
std::string Got(const YAML::Node& node) {
  if (node.IsMap()) return "an object";
  if (node.IsSequence()) return "a list";
  if (!node.IsScalar()) return "null";
  return node.Tag() == "?" ? "'" + node.Scalar() + "'" : "the string " + Quoted(node.Scalar());
}

// Reads the file's YAML tree (JSON is YAML) into the model, collecting every problem.
class Reader {
 public:
  Reader(std::string path, std::vector<std::string>& errors)
      : path_(std::move(path)), errors_(errors) {}

  BaselineFile File(const YAML::Node& root) {
    BaselineFile file;
    if (!Keys(root, "(file)", {"scenarios"}, {"scenarios"})) return file;
    const YAML::Node scenarios = root["scenarios"];
    if (!Map(scenarios, "scenarios")) return file;
    for (const auto& entry : scenarios) {
      const std::string name = entry.first.as<std::string>();
      file.scenarios[name] = Scenario(entry.second, "scenarios[" + Quoted(name) + "]");
    }
    return file;
  }

 private:
  void Error(const YAML::Node& at, const std::string& key, const std::string& problem) {
    errors_.push_back(params::Location(path_, at) + ": " + key + ": " + problem);
  }

  bool Map(const YAML::Node& node, const std::string& key) {
    if (node.IsMap()) return true;
    Error(node, key, "expected an object {...}, got " + Got(node));
    return false;
  }

  // True if `node` is a map with every key of `required` and no key outside `allowed`.
  bool Keys(const YAML::Node& node, const std::string& key,
            std::initializer_list<const char*> allowed,
            std::initializer_list<const char*> required) {
    if (!Map(node, key)) return false;
    bool ok = true;
    for (const auto& entry : node) {
      const std::string name = entry.first.as<std::string>();
      bool known = false;
      for (const char* a : allowed) known = known || name == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        Error(entry.first, Child(key, name), "unknown key (allowed: " + list + ")");
        ok = false;
      }
    }
    for (const char* r : required) {
      if (!node[r]) {
        Error(node, Child(key, r), "missing");
        ok = false;
      }
    }
    return ok;
  }

  static std::string Child(const std::string& parent, const std::string& name) {
    return parent == "(file)" ? name : parent + "." + name;
  }

  // A plain (unquoted) scalar that reads as a number of at least `min`.
  std::optional<double> Real(const YAML::Node& node, const std::string& key, double min) {
    double value = 0;
    const std::string text = node.IsScalar() ? node.Scalar() : "";
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (!node.IsScalar() || node.Tag() != "?" || ec != std::errc() ||
        end != text.data() + text.size() || !std::isfinite(value)) {
      Error(node, key, "expected a number, got " + Got(node));
      return std::nullopt;
    }
    if (value < min) {
      Error(node, key, Number(value) + " is out of range (at least " + Number(min) + ")");
      return std::nullopt;
    }
    return value;
  }

  // A plain scalar that reads as an integer of at least `min`.
  std::optional<std::uint64_t> Whole(const YAML::Node& node, const std::string& key,
                                     std::uint64_t min) {
    std::uint64_t value = 0;
    const std::string text = node.IsScalar() ? node.Scalar() : "";
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (!node.IsScalar() || node.Tag() != "?" || ec != std::errc() ||
        end != text.data() + text.size() || value < min) {
      Error(node, key,
            "expected an integer of at least " + std::to_string(min) + ", got " + Got(node));
      return std::nullopt;
    }
    return value;
  }

  ScenarioBaseline Scenario(const YAML::Node& node, const std::string& key) {
    ScenarioBaseline s;
    if (!Keys(node, key, {"what", "seed", "seeds", "metrics"}, {"seed", "seeds", "metrics"})) {
      return s;
    }
    if (node["what"]) {
      if (node["what"].IsScalar()) {
        s.what = node["what"].Scalar();
      } else {
        Error(node["what"], key + ".what", "expected a string, got " + Got(node["what"]));
      }
    }
    s.seed = Whole(node["seed"], key + ".seed", 0).value_or(0);
    s.seeds = static_cast<int>(Whole(node["seeds"], key + ".seeds", 1).value_or(1));
    const YAML::Node metrics = node["metrics"];
    if (!Map(metrics, key + ".metrics")) return s;
    for (const auto& entry : metrics) {
      const std::string name = entry.first.as<std::string>();
      const std::string metric_key = key + ".metrics[" + Quoted(name) + "]";
      s.metrics[name] =
          s.seeds == 1 ? Single(entry.second, metric_key) : Sample(entry.second, metric_key);
    }
    return s;
  }

  // One seed: {"baseline": x, "tolerance": {...}}.
  MetricBaseline Single(const YAML::Node& node, const std::string& key) {
    MetricBaseline m;
    if (!Keys(node, key, {"baseline", "tolerance"}, {"baseline", "tolerance"})) return m;
    const double value = Real(node["baseline"], key + ".baseline", -HUGE_VAL).value_or(0);
    m.sample = {value, 0, 1};
    m.samples = {value};
    m.tolerance = ToleranceOf(node["tolerance"], key + ".tolerance");
    return m;
  }

  // Several seeds: {"mean": m, "sd": s, "n": n, "samples": [...], "tolerance": {...}}.
  MetricBaseline Sample(const YAML::Node& node, const std::string& key) {
    MetricBaseline m;
    if (!Keys(node, key, {"mean", "sd", "n", "samples", "tolerance"},
              {"mean", "sd", "n", "tolerance"})) {
      return m;
    }
    m.sample.mean = Real(node["mean"], key + ".mean", -HUGE_VAL).value_or(0);
    m.sample.sd = Real(node["sd"], key + ".sd", 0).value_or(0);
    m.sample.n = static_cast<int>(Whole(node["n"], key + ".n", 1).value_or(1));
    m.tolerance = ToleranceOf(node["tolerance"], key + ".tolerance");
    const YAML::Node samples = node["samples"];
    if (!samples) return m;
    if (!samples.IsSequence()) {
      Error(samples, key + ".samples", "expected a list of numbers [...], got " + Got(samples));
      return m;
    }
    for (std::size_t i = 0; i < samples.size(); ++i) {
      m.samples.push_back(
          Real(samples[i], key + ".samples[" + std::to_string(i) + "]", -HUGE_VAL).value_or(0));
    }
    const SampleSummary of_samples = Summarise(m.samples);
    const auto near = [](double a, double b) {
      return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a));
    };
    if (of_samples.n != m.sample.n || !near(of_samples.mean, m.sample.mean) ||
        !near(of_samples.sd, m.sample.sd)) {
      Error(samples, key + ".samples",
            "mean " + Number(m.sample.mean) + ", sd " + Number(m.sample.sd) + ", n " +
                std::to_string(m.sample.n) + " do not match the samples (mean " +
                Number(of_samples.mean) + ", sd " + Number(of_samples.sd) + ", n " +
                std::to_string(of_samples.n) + ")");
    }
    return m;
  }

  Tolerance ToleranceOf(const YAML::Node& node, const std::string& key) {
    Tolerance t;
    if (!Keys(node, key, {"abs", "rel"}, {})) return t;
    if (node["abs"]) t.abs = Real(node["abs"], key + ".abs", 0);
    if (node["rel"]) t.rel = Real(node["rel"], key + ".rel", 0);
    if (!node["abs"] && !node["rel"]) Error(node, key, "needs abs or rel (or both)");
    return t;
  }

  std::string path_;
  std::vector<std::string>& errors_;
};

std::string ToleranceText(const Tolerance& t) {
  std::string text;
  if (t.abs) text += "\"abs\": " + Number(*t.abs);
  if (t.rel) text += std::string(t.abs ? ", " : "") + "\"rel\": " + Number(*t.rel);
  return "{" + text + "}";
}

std::string MetricText(const MetricBaseline& m, bool one_seed) {
  if (one_seed) {
    return "{\"baseline\": " + Number(m.sample.mean) +
           ", \"tolerance\": " + ToleranceText(m.tolerance) + "}";
  }
  std::string samples;
  for (double v : m.samples) samples += (samples.empty() ? "" : ", ") + Number(v);
  return "{\"mean\": " + Number(m.sample.mean) + ", \"sd\": " + Number(m.sample.sd) +
         ", \"n\": " + std::to_string(m.sample.n) + ", \"samples\": [" + samples +
         "], \"tolerance\": " + ToleranceText(m.tolerance) + "}";
}

}  // namespace

BaselineFile ParseBaselineFile(const std::string& text, const std::string& path) {
  const YAML::Node root = params::ParseYaml(text, path);
  std::vector<std::string> errors;
  BaselineFile file = Reader(path, errors).File(root);
  if (!errors.empty()) throw params::ValidationError(errors);
  return file;
}

BaselineFile ReadBaselineFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw params::ValidationError({path + ": cannot open the file"});
  std::stringstream text;
  text << in.rdbuf();
  return ParseBaselineFile(text.str(), path);
}

std::string BaselineFileText(const BaselineFile& file) {
  std::string text = "{\n  \"scenarios\": {";
  const char* scenario_sep = "\n";
  for (const auto& [name, s] : file.scenarios) {
    text += scenario_sep + std::string("    ") + Quoted(name) + ": {\n";
    if (!s.what.empty()) text += "      \"what\": " + Quoted(s.what) + ",\n";
    text += "      \"seed\": " + std::to_string(s.seed) +
            ",\n      \"seeds\": " + std::to_string(s.seeds) + ",\n      \"metrics\": {";
    const char* metric_sep = "\n";
    for (const auto& [path, m] : s.metrics) {
      text +=
          metric_sep + std::string("        ") + Quoted(path) + ": " + MetricText(m, s.seeds == 1);
      metric_sep = ",\n";
    }
    text += "\n      }\n    }";
    scenario_sep = ",\n";
  }
  return text + "\n  }\n}\n";
}

ScenarioBaseline RecordScenario(const ScenarioBaseline* previous, const ScenarioRuns& runs,
                                std::uint64_t seed, int seeds) {
  ScenarioBaseline s;
  s.what = previous != nullptr ? previous->what : "";
  s.seed = seed;
  s.seeds = seeds;
  for (const auto& [path, samples] : runs.metrics) {
    MetricBaseline& m = s.metrics[path];
    m.sample = Summarise(samples.values);
    m.samples = samples.values;
    const MetricBaseline* kept = nullptr;
    if (previous != nullptr) {
      const auto it = previous->metrics.find(path);
      if (it != previous->metrics.end()) kept = &it->second;
    }
    m.tolerance = kept != nullptr ? kept->tolerance
                                  : DefaultTolerance(samples.metric, m.sample.mean, runs.step_s);
  }
  return s;
}

}  // namespace swarmsim::cli
