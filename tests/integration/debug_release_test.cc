// A Debug build and the Release build compute the same runs: the quick start and a MUSCOP
// mission, each run once with the programs of this build and once with their Debug twins
// (SWARMSIM_DEBUG_TWINS, cmake/SwarmsimDebugTwins.cmake), leave byte-identical outputs.
// Each `swarmsim` starts the module programs found next to it, so a run of the twin
// `swarmsim` is a run of Debug programs only. Optimisation level and assertions must not
// change a single bit of a result; what may differ is only what run.json documents as
// wall-clock or per-run (docs/outputs.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

namespace fs = std::filesystem;

// Runs `scenario` (relative to the source tree) with the `swarmsim` of `bin_dir` into a
// fresh folder `name`; returns the folder.
std::string RunWith(const std::string& bin_dir, const std::string& scenario,
                    const std::string& name) {
  const std::string out = FreshDir(name);
  const CommandResult r = Shell(bin_dir + "/swarmsim run " + SWARMSIM_SOURCE_DIR + "/" + scenario +
                                " --quiet --out " + out);
  EXPECT_EQ(r.exit_code, 0) << bin_dir << "/swarmsim run " << scenario << ":\n" << r.output;
  return out;
}

// Every file under `dir`, as paths relative to it, sorted.
std::vector<std::string> Files(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), dir).string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// run.json without what docs/outputs.md lists as differing between equal runs (wall-clock
// fields, the CPU placement chosen from measured work, run id, bus) and without the program
// paths (the twins live elsewhere), one key per line.
std::string ComparableRunJson(const std::string& text) {
  nlohmann::json run = nlohmann::json::parse(text);
  for (const char* key : {"wall_time_s", "real_time_factor", "cpus", "run_id", "bus"}) {
    run.erase(key);
  }
  for (auto& participant : run["participants"]) {
    participant.erase("busy_s");
    participant.erase("program");
  }
  return run.dump(2) + "\n";
}

// "" when `a` and `b` are equal, else where they first differ: the line number and both
// lines for text, the byte offset for binary content.
std::string FirstDifference(const std::string& a, const std::string& b) {
  if (a == b) return "";
  std::size_t offset = 0;
  while (offset < a.size() && offset < b.size() && a[offset] == b[offset]) ++offset;
  if (a.find('\0') != std::string::npos || b.find('\0') != std::string::npos) {
    return "first differing byte at offset " + std::to_string(offset);
  }
  const std::size_t newline = offset == 0 ? std::string::npos : a.rfind('\n', offset - 1);
  const std::size_t begin = newline == std::string::npos ? 0 : newline + 1;
  const auto line_of = [begin](const std::string& text) {
    return begin >= text.size() ? std::string("<end of file>")
                                : text.substr(begin, text.find('\n', begin) - begin);
  };
  const auto line = std::count(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(begin), '\n') + 1;
  return "line " + std::to_string(line) + ":\n  release: " + line_of(a) +
         "\n  debug:   " + line_of(b);
}

// Runs `scenario` with both program sets and expects every output file byte-identical.
void ExpectDebugEqualsRelease(const std::string& scenario, const std::string& name) {
  const std::string release = RunWith(SWARMSIM_BIN_DIR, scenario, name + "_release");
  const std::string debug = RunWith(SWARMSIM_DEBUG_BIN_DIR, scenario, name + "_debug");
  const std::vector<std::string> files = Files(release);
  ASSERT_EQ(files, Files(debug)) << "the two runs wrote different files";
  for (const char* file : {"events.jsonl", "trajectories.csv", "radio.csv", "run.json"}) {
    EXPECT_NE(std::find(files.begin(), files.end(), file), files.end()) << file << " missing";
  }
  for (const std::string& file : files) {
    std::string a = ReadFile(release + "/" + file), b = ReadFile(debug + "/" + file);
    if (file == "run.json") {
      a = ComparableRunJson(a);
      b = ComparableRunJson(b);
    }
    const std::string difference = FirstDifference(a, b);
    EXPECT_TRUE(difference.empty()) << scenario << ": " << file << " differs, " << difference;
  }
}

TEST(DebugRelease, QuickStartIsByteIdentical) {
  ExpectDebugEqualsRelease("scenarios/quickstart.yaml", "debug_release_quickstart");
}

TEST(DebugRelease, MuscopQgcMissionIsByteIdentical) {
  ExpectDebugEqualsRelease("scenarios/muscop/qgc_control.yaml", "debug_release_muscop");
}

}  // namespace
}  // namespace swarmsim::testing
