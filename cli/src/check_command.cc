// `swarmsim check`: the command around the baseline file (baseline_file.h), the runs'
// metrics (run_metrics.h), their comparison (metric_comparison.h) and the JUnit report
// (junit_report.h).
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "swarmsim/cli/baseline_file.h"
#include "swarmsim/cli/catalogue.h"
#include "swarmsim/cli/commands.h"
#include "swarmsim/cli/junit_report.h"
#include "swarmsim/cli/metric_comparison.h"
#include "swarmsim/core/output_file.h"

namespace swarmsim::cli {

namespace {

namespace fs = std::filesystem;

// One scenario of the command line (or of the baseline file), ready to run.
struct Target {
  std::string path{};      // the scenario file to run
  std::string key{};       // its key in the baseline file: path relative to the file's folder
  std::string runs_dir{};  // <out>/<stem>: one seed-<n> folder per run
  scenario::Scenario scenario{};               // validated
  const ScenarioBaseline* recorded = nullptr;  // its entry in the file (null: none)
  std::uint64_t seed = 0;                      // first seed
  int seeds = 1;                               // runs
};

// What the runs of one target gave.
struct Measured {
  ScenarioRuns runs;                  // the metrics of the completed runs
  std::vector<std::string> failures;  // "<key>: seed 8: run failed: <reason>", one per failed run
  double wall_s = 0;                  // wall time of all its runs [s]
};

// Thrown for a usage or input error (exit 2); what() is the message.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What the check says of metrics that only some runs report, as often as recorded.
constexpr const char* kPartialNote =
    "reported by only some runs (as often as recorded), not compared";

// "a, b, c" of the first few `names`, ", ..." after them.
std::string Names(const std::vector<std::string>& names) {
  constexpr std::size_t kShown = 5;
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < kShown; ++i) {
    text += (i == 0 ? "" : ", ") + names[i];
  }
  return names.size() > kShown ? text + ", ..." : text;
}

// "<key>: 3 metrics <what>: a, b, c" on stdout, if there are any `names`.
void Note(const std::string& key, const std::vector<std::string>& names, const char* what) {
  if (names.empty()) return;
  std::cout << key << ": " << names.size() << " metrics " << what << ": " << Names(names) << "\n";
}

// The targets of `options`, validated, in command-line (else file) order.
std::vector<Target> Targets(const CheckOptions& options, const BaselineFile& file) {
  const fs::path dir = fs::absolute(options.baseline_path).lexically_normal().parent_path();
  std::vector<Target> targets;
  for (const std::string& path : options.scenarios) {
    targets.push_back(
        {.path = path,
         .key = fs::absolute(path).lexically_normal().lexically_relative(dir).string()});
  }
  if (options.scenarios.empty()) {
    for (const auto& [key, s] : file.scenarios) {
      targets.push_back({.path = (dir / key).lexically_normal().string(), .key = key});
    }
  }
  if (targets.empty()) {
    throw InputError("swarmsim check: no scenario given, and " + options.baseline_path +
                     " holds none");
  }
  std::set<std::string> dirs;
  for (Target& t : targets) {
    t.scenario = ScenarioCatalogue().Load(t.path);
    const auto entry = file.scenarios.find(t.key);
    if (entry != file.scenarios.end()) t.recorded = &entry->second;
    if (t.recorded == nullptr && !options.record) {
      throw InputError(options.baseline_path + ": no baseline for " + t.key +
                       " (record one with --record)");
    }
    t.seeds = options.seeds.value_or(t.recorded != nullptr ? t.recorded->seeds : 1);
    t.seed =
        options.seed_base.value_or(t.recorded != nullptr ? t.recorded->seed : t.scenario.seed());
    if (!options.record && (t.seeds == 1) != (t.recorded->seeds == 1)) {
      throw InputError(options.baseline_path + ": " + t.key + " was recorded with " +
                       std::to_string(t.recorded->seeds) + " seed(s); check it with " +
                       (t.recorded->seeds == 1 ? "one seed" : "--seeds 2 or more") +
                       ", or record it again with --seeds " + std::to_string(t.seeds));
    }
    const std::string stem = options.out_dir + "/" + fs::path(t.path).stem().string();
    t.runs_dir = stem;
    for (int n = 2; !dirs.insert(t.runs_dir).second; ++n)
      t.runs_dir = stem + "-" + std::to_string(n);
  }
  return targets;
}

// Runs every seed of `t` as `swarmsim run` does. Returns false if interrupted.
bool Measure(const Target& t, Measured& out) {
  const auto start = std::chrono::steady_clock::now();
  const MetricClasses classes(t.scenario, ScenarioCatalogue());
  out.runs.step_s = NsToSeconds(t.scenario.step_ns());
  for (int i = 0; i < t.seeds; ++i) {
    RunOptions run;
    run.scenario_path = t.path;
    run.seed = t.seed + static_cast<std::uint64_t>(i);
    run.out_dir = t.runs_dir + "/seed-" + std::to_string(*run.seed);
    run.quiet = true;
    const int code = RunScenario(run);
    if (code == 130) return false;
    std::ifstream in(run.out_dir + "/run.json");
    const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    if (code == 0 && report.is_object()) {
      out.runs.Add(report["metrics"], classes);
    } else {
      const std::string reason = report.is_object() && report.contains("failure")
                                     ? report["failure"]["reason"].get<std::string>()
                                     : "exit code " + std::to_string(code);
      out.failures.push_back(t.key + ": seed " + std::to_string(*run.seed) +
                             ": run failed: " + reason + " (" + run.out_dir + ")");
    }
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

// "7" or "7-16": the seeds of `t`.
std::string Seeds(const Target& t) {
  const std::uint64_t last = t.seed + static_cast<std::uint64_t>(t.seeds) - 1;
  return std::to_string(t.seed) + (t.seeds == 1 ? "" : "-" + std::to_string(last));
}

// The JUnit suite of one checked scenario.
JunitSuite Suite(const Target& t, const Measured& m, const ScenarioVerdict& verdict) {
  JunitSuite suite{t.key, m.wall_s, {{"scenario", t.path}, {"seeds", Seeds(t)}}, {}};
  for (const std::string& failure : m.failures) {
    suite.cases.push_back(
        {.name = "run", .result = JunitCase::Result::kError, .type = "run", .message = failure});
  }
  for (const MetricVerdict& v : verdict.metrics) {
    switch (v.outcome) {
      case Outcome::kPassed:
        suite.cases.push_back({.name = v.metric});
        break;
      case Outcome::kDrifted:
      case Outcome::kMissing:
        suite.cases.push_back({.name = v.metric,
                               .result = JunitCase::Result::kFailed,
                               .type = v.outcome == Outcome::kDrifted ? "drift" : "missing",
                               .message = v.line});
        break;
      case Outcome::kNew:
      case Outcome::kPartial:
        suite.cases.push_back({.name = v.metric,
                               .result = JunitCase::Result::kSkipped,
                               .message = v.outcome == Outcome::kNew
                                              ? "not in the baseline, not compared"
                                              : kPartialNote});
        break;
    }
  }
  return suite;
}

std::string Timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

std::string Hostname() {
  char name[256] = "";
  return ::gethostname(name, sizeof name - 1) == 0 && name[0] != '\0' ? name : "localhost";
}

// Writes `text` to `path` (WriteOutputFile: a baseline that cannot be written stays as
// it was); "swarmsim check: cannot write PATH: REASON" as an InputError when it cannot.
void WriteFile(const std::string& path, const std::string& text) {
  try {
    WriteOutputFile(path, text);
  } catch (const OutputError& e) {
    throw InputError(std::string("swarmsim check: ") + e.what());
  }
}

// Records the runs `m` of `t` into `file`, naming the metrics it no longer has.
void Record(const Target& t, const Measured& m, BaselineFile& file) {
  ScenarioBaseline now = RecordScenario(t.recorded, m.runs, t.seed, t.seeds);
  std::vector<std::string> dropped;
  if (t.recorded != nullptr) {
    for (const auto& [path, b] : t.recorded->metrics) {
      if (!now.metrics.contains(path)) dropped.push_back(path);
    }
  }
  Note(t.key, dropped, "no longer reported, dropped");
  file.scenarios[t.key] = std::move(now);
}

// Compares the runs `m` of `t` with its baseline and prints the drift lines and notes.
ScenarioVerdict Compare(const Target& t, const Measured& m) {
  if (m.runs.runs == 0) return {t.key, {}, 0, 0};  // every run failed: nothing to compare
  ScenarioVerdict verdict = CompareScenario(t.key, *t.recorded, m.runs);
  for (const MetricVerdict& v : verdict.metrics) {
    if (!v.line.empty()) std::cout << v.line << "\n";
  }
  Note(t.key, verdict.With(Outcome::kNew),
       "not in the baseline, not compared (--record adds them)");
  Note(t.key, verdict.With(Outcome::kPartial), kPartialNote);
  return verdict;
}

int Check(const CheckOptions& options) {
  BaselineFile file;
  if (!options.record || fs::exists(options.baseline_path)) {
    file = ReadBaselineFile(options.baseline_path);
  }
  const std::vector<Target> targets = Targets(options, file);
  BaselineFile recorded = file;
  std::vector<JunitSuite> suites;
  bool failed = false;
  std::size_t metrics = 0, drifted = 0;
  for (const Target& t : targets) {
    Measured m;
    if (!Measure(t, m)) return 130;
    for (const std::string& failure : m.failures) std::cout << failure << "\n";
    failed = failed || !m.failures.empty();
    if (options.record) {
      if (!m.failures.empty()) continue;  // the file keeps what it had
      Record(t, m, recorded);
      metrics += recorded.scenarios.at(t.key).metrics.size();
      continue;
    }
    const ScenarioVerdict verdict = Compare(t, m);
    metrics += verdict.metrics.size();
    drifted += verdict.With(Outcome::kDrifted).size() + verdict.With(Outcome::kMissing).size();
    failed = failed || verdict.Failed();
    suites.push_back(Suite(t, m, verdict));
  }
  const std::string scenarios =
      std::to_string(targets.size()) + (targets.size() == 1 ? " scenario" : " scenarios");
  if (options.record) {
    WriteFile(options.baseline_path, BaselineFileText(recorded));
    std::cout << "swarmsim check: recorded " << scenarios << ", " << metrics << " metrics, in "
              << options.baseline_path << "\n";
  } else {
    if (!options.junit_path.empty()) {
      WriteFile(options.junit_path, JunitXml(suites, Timestamp(), Hostname()));
    }
    std::cout << "swarmsim check: " << scenarios << ", " << metrics << " metrics, " << drifted
              << " drifted\n";
  }
  return failed ? 1 : 0;
}

}  // namespace

int CheckScenarios(const CheckOptions& options) {
  try {
    return Check(options);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
  } catch (const params::ValidationError& e) {
    std::cerr << e.what() << "\n";
  }
  return 2;
}

}  // namespace swarmsim::cli
