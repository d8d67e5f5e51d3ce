// The baseline file: what a user writes by hand reads back, every mistake is named with
// its line, and the written layout is fixed so that re-recording changes no byte.
#include "swarmsim/cli/baseline_file.h"

#include <gtest/gtest.h>

#include "swarmsim/core/schema.h"

namespace swarmsim::cli {
namespace {

using scenario::MetricKind;

std::string ErrorOf(const std::string& text) {
  try {
    ParseBaselineFile(text, "b.json");
  } catch (const params::ValidationError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(BaselineFile, ReadsOneSeedAndSeveralSeedScenarios) {
  const BaselineFile f = ParseBaselineFile(R"({
  "scenarios": {
    "a.yaml": {
      "what": "four UAVs",
      "seed": 7,
      "seeds": 1,
      "metrics": {
        "takeoff.plan.takeoff_time_s": {"baseline": 31.4, "tolerance": {"abs": 0.5}},
        "netsim.delivery_ratio": {"baseline": 0.98, "tolerance": {"abs": 0.001, "rel": 0.01}}
      }
    },
    "../b.yaml": {
      "seed": 100,
      "seeds": 3,
      "metrics": {
        "engine.energy_wh.0": {"mean": 2, "sd": 1, "n": 3, "samples": [1, 2, 3], "tolerance": {"rel": 0.001}},
        "muscop.mission_time_s": {"mean": 120.5, "sd": 0.5, "n": 12, "tolerance": {"abs": 0.01}}
      }
    }
  }
})",
                                           "b.json");
  ASSERT_EQ(f.scenarios.size(), 2u);
  const ScenarioBaseline& a = f.scenarios.at("a.yaml");
  EXPECT_EQ(a.what, "four UAVs");
  EXPECT_EQ(a.seed, 7u);
  EXPECT_EQ(a.seeds, 1);
  const MetricBaseline& t = a.metrics.at("takeoff.plan.takeoff_time_s");
  EXPECT_EQ(t.sample.mean, 31.4);
  EXPECT_EQ(t.sample.n, 1);
  EXPECT_EQ(t.tolerance.abs, 0.5);
  EXPECT_FALSE(t.tolerance.rel);
  EXPECT_EQ(a.metrics.at("netsim.delivery_ratio").tolerance.rel, 0.01);
  const ScenarioBaseline& b = f.scenarios.at("../b.yaml");
  EXPECT_EQ(b.seeds, 3);
  const MetricBaseline& e = b.metrics.at("engine.energy_wh.0");
  EXPECT_EQ(e.samples, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(e.sample.sd, 1);
  // mean, sd and n alone are a baseline too (e.g. from a published table).
  EXPECT_EQ(b.metrics.at("muscop.mission_time_s").sample.n, 12);
}

TEST(BaselineFile, EveryMistakeIsNamedWithItsLine) {
  EXPECT_EQ(
      ErrorOf(R"({
  "scenarios": {
    "a.yaml": {
      "seed": -1,
      "seeds": 1,
      "metrics": {
        "m1": {"baseline": "31.4", "tolerance": {"abs": 0.5}},
        "m2": {"baseline": 3, "tolerance": {}},
        "m3": {"baseline": 3, "tolerance": {"abs": -1, "relative": 0.1}},
        "m4": {"baseline": 3}
      }
    }
  }
})"),
      "b.json:4: scenarios[\"a.yaml\"].seed: expected an integer of at least 0, got '-1'\n"
      "b.json:7: scenarios[\"a.yaml\"].metrics[\"m1\"].baseline: expected a number, got "
      "the string \"31.4\"\n"
      "b.json:8: scenarios[\"a.yaml\"].metrics[\"m2\"].tolerance: needs abs or rel (or both)\n"
      "b.json:9: scenarios[\"a.yaml\"].metrics[\"m3\"].tolerance.relative: unknown key "
      "(allowed: abs, rel)\n"
      "b.json:10: scenarios[\"a.yaml\"].metrics[\"m4\"].tolerance: missing");
}

TEST(BaselineFile, ASampleMustAgreeWithItsSummary) {
  EXPECT_EQ(
      ErrorOf(R"({"scenarios": {"a.yaml": {"seed": 1, "seeds": 2, "metrics": {
  "m": {"mean": 5, "sd": 1, "n": 2, "samples": [1, 2], "tolerance": {"abs": 0}}}}}})"),
      "b.json:2: scenarios[\"a.yaml\"].metrics[\"m\"].samples: mean 5, sd 1, n 2 do not match "
      "the samples (mean 1.5, sd 0.7071067811865476, n 2)");
}

TEST(BaselineFile, AOneSeedMetricHasNoSample) {
  EXPECT_EQ(ErrorOf(R"({"scenarios": {"a.yaml": {"seed": 1, "seeds": 1, "metrics": {
  "m": {"mean": 5, "sd": 1, "n": 2, "tolerance": {"abs": 0}}}}}})"),
            "b.json:2: scenarios[\"a.yaml\"].metrics[\"m\"].mean: unknown key (allowed: baseline, "
            "tolerance)\n"
            "b.json:2: scenarios[\"a.yaml\"].metrics[\"m\"].sd: unknown key (allowed: baseline, "
            "tolerance)\n"
            "b.json:2: scenarios[\"a.yaml\"].metrics[\"m\"].n: unknown key (allowed: baseline, "
            "tolerance)\n"
            "b.json:2: scenarios[\"a.yaml\"].metrics[\"m\"].baseline: missing");
}

TEST(BaselineFile, SyntaxErrorsAndAWrongTopLevelAreNamed) {
  EXPECT_EQ(ErrorOf("{\"scenarios\": {\n  \"a.yaml\": {\"seed\": 1 \"seeds\": 1}}}\n"),
            "b.json:2: (syntax): end of map flow not found");
  EXPECT_EQ(ErrorOf("{\"scenario\": {}}"),
            "b.json:1: scenario: unknown key (allowed: scenarios)\nb.json:1: scenarios: missing");
  EXPECT_EQ(ErrorOf("[]"), "b.json:1: (file): expected an object {...}, got a list");
}

// Runs of a scenario with a 10 ms step: a time, a count, a rate and a value.
ScenarioRuns SomeRuns(const std::vector<std::vector<double>>& values) {
  ScenarioRuns runs;
  runs.step_s = 0.01;
  const char* paths[] = {"m.time_s", "m.count", "m.delivery_ratio", "m.energy_wh"};
  const MetricKind kinds[] = {MetricKind::kTime, MetricKind::kCount, MetricKind::kRate,
                              MetricKind::kValue};
  for (int i = 0; i < 4; ++i) runs.metrics[paths[i]] = {{.kind = kinds[i]}, values[i]};
  return runs;
}

TEST(BaselineFile, RecordingWritesOneMetricPerLineWithDefaultTolerances) {
  BaselineFile f;
  f.scenarios["s.yaml"] = RecordScenario(nullptr, SomeRuns({{31.4}, {7}, {0.975}, {12.5}}), 7, 1);
  EXPECT_EQ(BaselineFileText(f),
            "{\n"
            "  \"scenarios\": {\n"
            "    \"s.yaml\": {\n"
            "      \"seed\": 7,\n"
            "      \"seeds\": 1,\n"
            "      \"metrics\": {\n"
            "        \"m.count\": {\"baseline\": 7, \"tolerance\": {\"abs\": 0}},\n"
            "        \"m.delivery_ratio\": {\"baseline\": 0.975, \"tolerance\": {\"rel\": 0.01}},\n"
            "        \"m.energy_wh\": {\"baseline\": 12.5, \"tolerance\": {\"rel\": 0.001}},\n"
            "        \"m.time_s\": {\"baseline\": 31.4, \"tolerance\": {\"abs\": 0.01}}\n"
            "      }\n"
            "    }\n"
            "  }\n"
            "}\n");
}

TEST(BaselineFile, ReRecordingKeepsHandSetTolerancesAndWhatAndIsByteStable) {
  BaselineFile f = ParseBaselineFile(R"({"scenarios": {"s.yaml": {"what": "a test", "seed": 3,
    "seeds": 2, "metrics": {"m.time_s": {"mean": 1, "sd": 0, "n": 2, "tolerance": {"abs": 0.5}},
    "m.gone": {"mean": 1, "sd": 0, "n": 2, "tolerance": {"abs": 0}}}}}})",
                                     "b.json");
  const ScenarioRuns runs = SomeRuns({{31.4, 31.6}, {7, 8}, {0.975, 0.97}, {12.5, 12.25}});
  f.scenarios["s.yaml"] = RecordScenario(&f.scenarios.at("s.yaml"), runs, 3, 2);
  const ScenarioBaseline& s = f.scenarios.at("s.yaml");
  EXPECT_EQ(s.what, "a test");
  EXPECT_EQ(s.metrics.at("m.time_s").tolerance.abs, 0.5);
  EXPECT_FALSE(s.metrics.contains("m.gone"));
  EXPECT_EQ(s.metrics.at("m.count").sample.mean, 7.5);
  const std::string text = BaselineFileText(f);
  EXPECT_NE(text.find("\"m.time_s\": {\"mean\": 31.5, \"sd\": 0.14142135623731153, \"n\": 2, "
                      "\"samples\": [31.4, 31.6], \"tolerance\": {\"abs\": 0.5}}"),
            std::string::npos)
      << text;
  // Read back and recorded from the same runs again: the same bytes.
  BaselineFile again = ParseBaselineFile(text, "b.json");
  again.scenarios["s.yaml"] = RecordScenario(&again.scenarios.at("s.yaml"), runs, 3, 2);
  EXPECT_EQ(BaselineFileText(again), text);
}

TEST(BaselineFile, AnEmptyFileIsValidJsonThatReadsBack) {
  EXPECT_EQ(BaselineFileText({}), "{\n  \"scenarios\": {\n  }\n}\n");
  EXPECT_TRUE(ParseBaselineFile(BaselineFileText({}), "b.json").scenarios.empty());
}

}  // namespace
}  // namespace swarmsim::cli
