// Protocol-timing regression: each tests/baselines/<name>.json names a scenario and
// metrics of its run.json with a stored baseline value and a tolerance; the test runs
// the scenario and fails, naming metric, baseline, measured and tolerance, for every
// metric further than its tolerance from its baseline. Runs are deterministic, so a
// change is a change of the code; the tolerance is the change we accept unnoticed.
// `make baselines` (SWARMSIM_RECORD_BASELINES=1) writes the measured values back as
// the new baselines instead, keeping the metrics and tolerances (docs/muscop.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

namespace fs = std::filesystem;

// The baseline files, sorted by name.
std::vector<std::string> BaselineFiles() {
  std::vector<std::string> files;
  for (const auto& e :
       fs::directory_iterator(std::string(SWARMSIM_SOURCE_DIR) + "/tests/baselines")) {
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Dotted metric path ("muscop.wait_s_mean.1") as a JSON pointer into run.json `metrics`.
nlohmann::json::json_pointer PointerOf(const std::string& dotted) {
  std::string pointer;
  std::istringstream parts(dotted);
  for (std::string part; std::getline(parts, part, '.');) pointer += "/" + part;
  return nlohmann::json::json_pointer(pointer);
}

class Baselines : public ::testing::TestWithParam<std::string> {};

TEST_P(Baselines, MetricsStayWithinTheirToleranceOfTheStoredBaseline) {
  const std::string file = GetParam();
  nlohmann::json baseline = nlohmann::json::parse(ReadFile(file));
  const std::string name = fs::path(file).stem().string();
  const std::string out = FreshDir("baseline_" + name);
  const CommandResult r =
      Swarmsim("run " + std::string(SWARMSIM_SOURCE_DIR) + "/" +
               baseline["scenario"].get<std::string>() + " --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json metrics = nlohmann::json::parse(ReadFile(out + "/run.json"))["metrics"];
  const bool record = std::getenv("SWARMSIM_RECORD_BASELINES") != nullptr;
  for (auto& [metric, entry] : baseline["metrics"].items()) {
    const auto pointer = PointerOf(metric);
    ASSERT_TRUE(metrics.contains(pointer)) << name << ": " << metric << ": not in run.json metrics";
    const double measured = metrics[pointer].get<double>();
    if (record) {
      entry["baseline"] = measured;
      continue;
    }
    const double expected = entry["baseline"].get<double>();
    const double tolerance = entry["tolerance"].get<double>();
    char line[512];
    std::snprintf(line, sizeof line, "%s: %s: baseline %.6g, measured %.6g, tolerance %.6g",
                  name.c_str(), metric.c_str(), expected, measured, tolerance);
    EXPECT_LE(std::abs(measured - expected), tolerance) << line;
  }
  if (record) {
    std::ofstream(file) << baseline.dump(2) << "\n";
    std::printf("recorded %s\n", file.c_str());
  }
}

INSTANTIATE_TEST_SUITE_P(Stored, Baselines, ::testing::ValuesIn(BaselineFiles()),
                         [](const ::testing::TestParamInfo<std::string>& test) {
                           return fs::path(test.param).stem().string();
                         });

}  // namespace
}  // namespace swarmsim::testing
