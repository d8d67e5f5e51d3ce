// `swarmsim check` as a user runs it on tests/scenarios/check_takeoff.yaml (5 UAVs take
// off over dcf_80211): a recorded baseline passes on the unchanged scenario; a changed
// parameter fails with the one-line report; recording twice changes no byte; the JUnit
// report is valid against the JUnit schema; over seeds, a 10 % longer take-off is
// caught and 20 unchanged seed sets pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "run_helpers.h"
#include "swarmsim/core/schema.h"

namespace swarmsim::testing {
namespace {

// The take-off's protocol timing, and the parameter change that stretches it by 10 %:
// the air formation at 23 m instead of 20 m.
constexpr const char* kTiming = "takeoff.plan.takeoff_time_s";
constexpr const char* kAltitude = "altitude_m: 20,";
constexpr const char* kHigher = "altitude_m: 23,";

class CheckCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = FreshDir(std::string("check_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
    WriteScenario(ReadFile(TestScenario("check_takeoff.yaml")));
  }

  void WriteScenario(const std::string& text) const {
    std::ofstream(dir_ + "/takeoff.yaml") << text;
  }

  // The scenario with `from` replaced by `to`.
  void Change(const std::string& from, const std::string& to) const {
    std::string text = ReadFile(dir_ + "/takeoff.yaml");
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    WriteScenario(text.replace(at, from.size(), to));
  }

  // `swarmsim check takeoff.yaml --baseline <dir>/baseline.json <args>`, runs in <dir>/runs.
  CommandResult Check(const std::string& args) const {
    return Swarmsim("check " + dir_ + "/takeoff.yaml --baseline " + baseline() + " --out " + dir_ +
                    "/runs " + args);
  }

  std::string baseline() const { return dir_ + "/baseline.json"; }

  std::string dir_;
};

// The lines of `output` that report a drift of the scenario "takeoff.yaml".
std::vector<std::string> DriftLines(const std::string& output) {
  std::vector<std::string> lines;
  std::istringstream in(output);
  const std::regex drift("takeoff\\.yaml: [^ ]+: baseline .*, measured .*, tolerance .*");
  for (std::string line; std::getline(in, line);) {
    if (std::regex_match(line, drift)) lines.push_back(line);
  }
  return lines;
}

TEST_F(CheckCommand, ARecordedBaselinePassesOnTheUnchangedScenario) {
  const CommandResult record = Check("--record");
  ASSERT_EQ(record.exit_code, 0) << record.output;
  const nlohmann::json file = nlohmann::json::parse(ReadFile(baseline()));
  const nlohmann::json& s = file["scenarios"]["takeoff.yaml"];
  EXPECT_EQ(s["seed"], 7);
  EXPECT_EQ(s["seeds"], 1);
  EXPECT_GT(s["metrics"][kTiming]["baseline"].get<double>(), 5);
  EXPECT_EQ(s["metrics"][kTiming]["tolerance"], nlohmann::json({{"abs", 0.02}}));
  EXPECT_EQ(s["metrics"]["engine.crashes"]["tolerance"], nlohmann::json({{"abs", 0}}));
  EXPECT_FALSE(s["metrics"].contains("takeoff.plan.planning_cpu_s"));  // CPU time: not compared

  const CommandResult check = Check("");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_EQ(DriftLines(check.output), std::vector<std::string>{}) << check.output;
  EXPECT_NE(check.output.find("swarmsim check: 1 scenario, "), std::string::npos) << check.output;
  EXPECT_NE(check.output.find(" metrics, 0 drifted"), std::string::npos) << check.output;
}

TEST_F(CheckCommand, AChangedParameterFailsWithTheOneLineReport) {
  ASSERT_EQ(Check("--record").exit_code, 0);
  const double recorded = nlohmann::json::parse(
      ReadFile(baseline()))["scenarios"]["takeoff.yaml"]["metrics"][kTiming]["baseline"];
  Change(kAltitude, kHigher);
  const CommandResult check = Check("");
  EXPECT_EQ(check.exit_code, 1) << check.output;
  const double measured = nlohmann::json::parse(ReadFile(
      dir_ + "/runs/takeoff/seed-7/run.json"))["metrics"]["takeoff"]["plan"]["takeoff_time_s"];
  EXPECT_GT(measured, recorded * 1.05);
  const std::string line = std::string("takeoff.yaml: ") + kTiming + ": baseline " +
                           params::ShortestText(recorded) + ", measured " +
                           params::ShortestText(measured) + ", tolerance 0.02";
  const std::vector<std::string> lines = DriftLines(check.output);
  EXPECT_NE(std::find(lines.begin(), lines.end(), line), lines.end()) << check.output;
  EXPECT_NE(check.output.find(" " + std::to_string(lines.size()) + " drifted"), std::string::npos)
      << check.output;
}

TEST_F(CheckCommand, RecordingTwiceLeavesTheFileByteForByteUnchanged) {
  ASSERT_EQ(Check("--record").exit_code, 0);
  // A tolerance set by hand survives re-recording.
  std::string text = ReadFile(baseline());
  const std::string timing = std::string("\"") + kTiming + "\": {\"baseline\": ";
  const std::size_t at = text.find("{\"abs\": 0.02}", text.find(timing));
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 13, "{\"abs\": 0.5}");
  std::ofstream(baseline()) << text;
  ASSERT_EQ(Check("--record").exit_code, 0);
  const std::string once = ReadFile(baseline());
  EXPECT_EQ(once, text);
  ASSERT_EQ(Check("--record").exit_code, 0);
  EXPECT_EQ(ReadFile(baseline()), once);
}

TEST_F(CheckCommand, TheJunitReportIsValidAgainstTheJunitSchema) {
  ASSERT_EQ(Check("--record").exit_code, 0);
  Change(kAltitude, kHigher);
  const std::string xml = dir_ + "/report.xml";
  EXPECT_EQ(Check("--junit " + xml).exit_code, 1);
  const std::string report = ReadFile(xml);
  EXPECT_NE(report.find("<testsuite name=\"takeoff.yaml\""), std::string::npos) << report;
  EXPECT_NE(report.find(std::string("<testcase name=\"") + kTiming + "\""), std::string::npos);
  EXPECT_NE(report.find("<failure type=\"drift\""), std::string::npos);
  const CommandResult lint = Shell("xmllint --noout --schema " + std::string(SWARMSIM_SOURCE_DIR) +
                                   "/tests/junit/JUnit.xsd " + xml);
  EXPECT_EQ(lint.exit_code, 0) << lint.output;
  // A report that cannot be written fails the check, and a device stays a device.
  const CommandResult full = Check("--junit /dev/full");
  EXPECT_EQ(full.exit_code, 2);
  EXPECT_NE(full.output.find("swarmsim check: cannot write /dev/full: No space left on device"),
            std::string::npos)
      << full.output;
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full"));
}

TEST_F(CheckCommand, ABadBaselineFileNamesFileLineAndKey) {
  std::ofstream(baseline())
      << "{\"scenarios\": {\n  \"takeoff.yaml\": {\"seed\": 7, \"seeds\": 1,\n"
         "    \"metrics\": {\"engine.crashes\": {\"baseline\": 0}}}}}\n";
  const CommandResult check = Check("");
  EXPECT_EQ(check.exit_code, 2);
  EXPECT_EQ(check.output, baseline() +
                              ":3: scenarios[\"takeoff.yaml\"].metrics[\"engine.crashes\"]."
                              "tolerance: missing\n");
  EXPECT_EQ(Swarmsim("check " + dir_ + "/takeoff.yaml").exit_code, 2);  // no --baseline
}

// Seeds per side of the multi-seed checks.
constexpr int kSeeds = 4;

TEST_F(CheckCommand, OverSeedsATenPercentLongerTakeOffIsCaught) {
  ASSERT_EQ(Check("--record --seeds " + std::to_string(kSeeds) + " --seed-base 1000").exit_code, 0);
  Change(kAltitude, kHigher);
  const CommandResult check = Check("--seed-base 2000");
  EXPECT_EQ(check.exit_code, 1) << check.output;
  const std::regex timing(std::string("takeoff\\.yaml: ") + kTiming +
                          ": baseline [0-9.]+ ± [0-9.e-]+, measured [0-9.]+ ± [0-9.e-]+, "
                          "tolerance 0\\.02 \\(Welch p [0-9.e-]+ < [0-9.e-]+\\)");
  bool found = false;
  for (const std::string& line : DriftLines(check.output))
    found = found || std::regex_match(line, timing);
  EXPECT_TRUE(found) << check.output;
  // The change is a real 10 %: the measured mean against the recorded one.
  double sum = 0;
  for (int seed = 2000; seed < 2000 + kSeeds; ++seed) {
    sum +=
        nlohmann::json::parse(ReadFile(dir_ + "/runs/takeoff/seed-" + std::to_string(seed) +
                                       "/run.json"))["metrics"]["takeoff"]["plan"]["takeoff_time_s"]
            .get<double>();
  }
  const double recorded = nlohmann::json::parse(
      ReadFile(baseline()))["scenarios"]["takeoff.yaml"]["metrics"][kTiming]["mean"];
  EXPECT_NEAR(sum / kSeeds / recorded, 1.10, 0.02);
}

TEST_F(CheckCommand, OverSeedsTwentyUnchangedSeedSetsPass) {
  ASSERT_EQ(Check("--record --seeds " + std::to_string(kSeeds) + " --seed-base 1000").exit_code, 0);
  int false_alarms = 0;
  for (int set = 1; set <= 20; ++set) {
    const CommandResult check = Check("--seed-base " + std::to_string(1000 + set * kSeeds));
    EXPECT_EQ(check.exit_code, 0) << "seed set " << set << ":\n" << check.output;
    false_alarms += check.exit_code != 0;
  }
  std::printf("false alarms: %d of 20 unchanged seed sets\n", false_alarms);
}

}  // namespace
}  // namespace swarmsim::testing
