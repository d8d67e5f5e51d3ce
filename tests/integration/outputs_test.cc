// What a run leaves in its folder when writing goes wrong or the folder is contended:
// a full disk, a killed coordinator, two runs into one folder; a seed out of range.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

std::string Quickstart() { return std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/quickstart.yaml"; }

// The lines of `text` (without their newlines); `whole` says whether the last one ended.
std::vector<std::string> Lines(const std::string& text, bool* whole) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  *whole = text.empty() || text.back() == '\n';
  return lines;
}

// Whether nobody holds the run's lock on `out`/.lock.
bool LockIsFree(const std::string& out) {
  const int fd = ::open((out + "/.lock").c_str(), O_RDONLY);
  if (fd < 0) return true;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);
  return free;
}

TEST(Outputs, AFullDiskFailsTheRunAndWhatWasWrittenStaysWhole) {
  // The quick start writes ~1.5 MB; its folder gets a 300 KiB file system of its own
  // (a private mount namespace), copied out for reading when the run has ended.
  const std::string dir = FreshDir("disk_full");
  CommandResult r = Shell("mkdir " + dir + "/fs && unshare -m sh -c \"mount -t tmpfs -o size=300k tmpfs " +
                          dir + "/fs || exit 77; $SWARMSIM run " + Quickstart() + " --quiet --out " +
                          dir + "/fs/out; code=\\$?; cp -r " + dir + "/fs/out " + dir +
                          "/out; exit \\$code\"");
  if (r.exit_code == 77) GTEST_SKIP() << "no tmpfs can be mounted here: " << r.output;
  EXPECT_EQ(r.exit_code, 4) << r.output;
  const std::string out = dir + "/fs/out";
  EXPECT_NE(r.output.find("swarmsim: cannot write " + out + "/"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": No space left on device\n"), std::string::npos) << r.output;
  bool whole = false;
  const std::vector<std::string> events = Lines(ReadFile(dir + "/out/events.jsonl"), &whole);
  EXPECT_TRUE(whole);
  EXPECT_GT(events.size(), 10u);
  for (const std::string& line : events) EXPECT_TRUE(nlohmann::json::accept(line)) << line;
  const std::vector<std::string> rows = Lines(ReadFile(dir + "/out/trajectories.csv"), &whole);
  EXPECT_TRUE(whole);
  EXPECT_GT(rows.size(), 100u);
  for (const std::string& row : rows) EXPECT_EQ(std::count(row.begin(), row.end(), ','), 20) << row;
  const nlohmann::json run = nlohmann::json::parse(ReadFile(dir + "/out/run.json"), nullptr, false);
  ASSERT_TRUE(run.is_object()) << ReadFile(dir + "/out/run.json");
  EXPECT_EQ(run["status"], "failed");
  EXPECT_NE(run["failure"]["reason"].get<std::string>().find("No space left on device"),
            std::string::npos);
  EXPECT_GT(run["sim_time_s"].get<double>(), 1.0);
}

TEST(Outputs, ASecondRunIntoTheFolderOfARunningOneIsRefused) {
  const std::string out = FreshDir("busy");
  const int first = SwarmsimInBackground(
      "run " + TestScenario("long_hover.yaml") + " --quiet --out " + out, out + "/../busy.out");
  ASSERT_GT(ParticipantPid("swarmsim-engine", out), 0);  // the first run is going
  CommandResult second = Swarmsim("run " + Quickstart() + " --quiet --out " + out);
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_EQ(second.output,
            "swarmsim: " + out + " is in use by a running run (pid " + std::to_string(first) + ")\n");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_NE(ReadFile(out + "/events.jsonl"), "");  // the first run's outputs are still there
  ::kill(first, SIGINT);
  EXPECT_EQ(Wait(first), 130);
  EXPECT_EQ(nlohmann::json::parse(ReadFile(out + "/run.json"))["name"], "long_hover");
  EXPECT_TRUE(LockIsFree(out));
}

TEST(Outputs, AKilledCoordinatorLeavesTheSimTimeItReachedAndNoLock) {
  const std::string out = FreshDir("coordinator_killed");
  const int pid = SwarmsimInBackground(
      "run " + TestScenario("long_hover.yaml") + " --quiet --out " + out, out + "/../killed.out");
  std::vector<int> participants;
  for (const char* program : {"swarmsim-engine", "swarmsim-netsim", "swarmsim-heartbeat"})
    participants.push_back(ParticipantPid(program, out));
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // run.json is rewritten every 1 s
  EXPECT_FALSE(LockIsFree(out));
  ::kill(pid, SIGKILL);
  Wait(pid);
  const nlohmann::json run = nlohmann::json::parse(ReadFile(out + "/run.json"));
  EXPECT_EQ(run["status"], "running");
  EXPECT_GT(run["sim_time_s"].get<double>(), 0.5);
  EXPECT_GT(run["steps"].get<int>(), 50);
  EXPECT_TRUE(LockIsFree(out));  // what tells readers that the run crashed
  for (const int p : participants) {
    if (p > 0) ::kill(p, SIGKILL);  // they would wait 10 s for the coordinator
  }
}

TEST(BadInput, ANegativeSeedIsRefusedWithTheAllowedRange) {
  const std::string out = FreshDir("seed");
  CommandResult r = Swarmsim("run " + Quickstart() + " --seed -1 --quiet --out " + out);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.output.substr(0, r.output.find('\n')),
            "--seed: Value -1 not in range 0 to 9200000000000000000");
  EXPECT_EQ(ReadFile(out + "/run.json"), "");  // refused before the run
}

}  // namespace
}  // namespace swarmsim::testing
