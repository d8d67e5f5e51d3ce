#include "muscop_run.h"

#include <gtest/gtest.h>

#include <sstream>

#include "run_helpers.h"

namespace swarmsim::testing {

MuscopRun RunMuscop(const std::string& scenario, const std::string& tag) {
  const std::string out = FreshDir("muscop_" + scenario + tag);
  const CommandResult r = Swarmsim("run " + std::string(SWARMSIM_SOURCE_DIR) +
                                   "/scenarios/muscop/" + scenario + ".yaml --quiet --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json run = nlohmann::json::parse(ReadFile(out + "/run.json"));
  return {out, run["metrics"]["muscop"], run};
}

void ExpectBitIdentical(const MuscopRun& a, const MuscopRun& b) {
  for (const char* file : {"events.jsonl", "trajectories.csv", "radio.csv"}) {
    const std::string text = ReadFile(a.out + "/" + file);
    EXPECT_FALSE(text.empty()) << file;
    EXPECT_EQ(text, ReadFile(b.out + "/" + file)) << file << " differs";
  }
  EXPECT_EQ(a.metrics, b.metrics);
}

}  // namespace swarmsim::testing
