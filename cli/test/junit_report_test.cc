// The JUnit report: what CI services read, valid against the Ant/Jenkins schema
// (tests/junit/JUnit.xsd, checked with xmllint).
#include "swarmsim/cli/junit_report.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "scratch_dir.h"

namespace swarmsim::cli {
namespace {

using Result = JunitCase::Result;

const std::vector<JunitSuite> kSuites = {
    {"../scenarios/takeoff.yaml",
     12.3456,
     {{"seeds", "7-16"}},
     {{.name = "takeoff.plan.takeoff_time_s",
       .result = Result::kFailed,
       .type = "drift",
       .message = "takeoff.yaml: takeoff.plan.takeoff_time_s: baseline 31.4 ± 0.2, measured "
                  "34.5 ± 0.2, tolerance 0.01 (Welch p 1e-09 < 0.0005)"},
      {.name = "engine.crashes"},
      {.name = "muscop.uavs_landed",
       .result = Result::kSkipped,
       .message = "not in <the> baseline"},
      {.name = "run",
       .result = Result::kError,
       .type = "run",
       .message = "seed 8: \"failed\" & gone"}}},
    {"b.yaml", 0, {}, {}}};

TEST(JunitReport, OneSuitePerScenarioOneCasePerMetric) {
  const std::string expected = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<testsuites>
  <testsuite name="../scenarios/takeoff.yaml" package="swarmsim" id="0" timestamp="2024-05-01T12:00:00" hostname="ci" tests="4" failures="1" errors="1" skipped="1" time="12.346">
    <properties>
      <property name="seeds" value="7-16"/>
    </properties>
    <testcase name="takeoff.plan.takeoff_time_s" classname="../scenarios/takeoff.yaml" time="0">
      <failure type="drift" message="takeoff.yaml: takeoff.plan.takeoff_time_s: baseline 31.4 ± 0.2, measured 34.5 ± 0.2, tolerance 0.01 (Welch p 1e-09 &lt; 0.0005)">takeoff.yaml: takeoff.plan.takeoff_time_s: baseline 31.4 ± 0.2, measured 34.5 ± 0.2, tolerance 0.01 (Welch p 1e-09 &lt; 0.0005)</failure>
    </testcase>
    <testcase name="engine.crashes" classname="../scenarios/takeoff.yaml" time="0"/>
    <testcase name="muscop.uavs_landed" classname="../scenarios/takeoff.yaml" time="0">
      <skipped message="not in &lt;the&gt; baseline"/>
    </testcase>
    <testcase name="run" classname="../scenarios/takeoff.yaml" time="0">
      <error type="run" message="seed 8: &quot;failed&quot; &amp; gone">seed 8: &quot;failed&quot; &amp; gone</error>
    </testcase>
    <system-out/>
    <system-err/>
  </testsuite>
  <testsuite name="b.yaml" package="swarmsim" id="1" timestamp="2024-05-01T12:00:00" hostname="ci" tests="0" failures="0" errors="0" skipped="0" time="0.000">
    <properties>
    </properties>
    <system-out/>
    <system-err/>
  </testsuite>
</testsuites>
)xml";
  EXPECT_EQ(JunitXml(kSuites, "2024-05-01T12:00:00", "ci"), expected);
}

class JunitSchemaTest : public ScratchDirTest {
 protected:
  // xmllint's exit code validating `xml` (written to a file) against the schema.
  int Validate(const std::string& xml) const {
    const std::string path = (dir_ / "report.xml").string();
    std::ofstream(path) << xml;
    const std::string command = "xmllint --noout --schema " + std::string(SWARMSIM_SOURCE_DIR) +
                                "/tests/junit/JUnit.xsd " + path;
    return std::system(command.c_str());
  }
};

TEST_F(JunitSchemaTest, TheReportIsValidAgainstTheJunitSchema) {
  EXPECT_EQ(Validate(JunitXml(kSuites, "2024-05-01T12:00:00", "ci")), 0);
}

TEST_F(JunitSchemaTest, TheSchemaRejectsAReportWithoutItsRequiredParts) {
  // The check above can fail: a suite without its timestamp is refused.
  EXPECT_NE(Validate("<testsuites><testsuite name=\"a\" package=\"p\" id=\"0\" hostname=\"h\" "
                     "tests=\"0\" failures=\"0\" errors=\"0\" time=\"0\"><properties/>"
                     "<system-out/><system-err/></testsuite></testsuites>\n"),
            0);
}

}  // namespace
}  // namespace swarmsim::cli
