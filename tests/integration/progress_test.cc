// What `swarmsim run --progress` shows in a log (docs/outputs.md): plain lines while the
// run goes and a last line at the sim time it really ended, also when it ends early.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

TEST(Progress, APlainLogEndsWithTheSimTimeTheRunEndedAt) {
  // check_takeoff.yaml is planned for 60 s and ends when the take-off is done (~16 s).
  const std::string out = FreshDir("progress_plain");
  const CommandResult r =
      Swarmsim("run " + TestScenario("check_takeoff.yaml") + " --progress plain --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json run = nlohmann::json::parse(ReadFile(out + "/run.json"));
  const double sim_s = run["sim_time_s"].get<double>();
  ASSERT_LT(sim_s, 30.0);  // ended early
  char ended[64];
  std::snprintf(ended, sizeof ended, "swarmsim:  sim %8.1f s / 60.0 s  ended ", sim_s);
  EXPECT_NE(r.output.find(ended), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("swarmsim:  sim     12.0 s / 60.0 s   20%"), std::string::npos)
      << r.output;  // the 10 % marks it passed
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << r.output;  // no redrawing in a log

  const CommandResult quiet =
      Swarmsim("run " + TestScenario("check_takeoff.yaml") + " --quiet --out " + out);
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("swarmsim:  sim"), std::string::npos) << quiet.output;
  const CommandResult bad =
      Swarmsim("run " + TestScenario("check_takeoff.yaml") + " --progress sometimes");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--progress: sometimes not in {auto,tty,plain,none}"), std::string::npos)
      << bad.output;
}

}  // namespace
}  // namespace swarmsim::testing
