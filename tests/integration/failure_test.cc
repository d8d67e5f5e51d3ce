// What a user sees when a run goes wrong: a dead or hung participant, Ctrl-C,
// a bad scenario. The run stops quickly, names the culprit, keeps its outputs.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

using Clock = std::chrono::steady_clock;

// Every line of events.jsonl parses: what was written before a failure stays readable.
void ExpectReadableEvents(const std::string& out) {
  std::istringstream events(ReadFile(out + "/events.jsonl"));
  int lines = 0;
  for (std::string line; std::getline(events, line); ++lines) {
    EXPECT_TRUE(nlohmann::json::accept(line)) << line;
  }
  EXPECT_GT(lines, 0);
}

struct Interrupted {
  std::string out;
  int exit_code;
  double seconds_after_fault;
  std::string log;
  nlohmann::json run;
};

// Starts the long scenario, waits until it flies, applies `fault` to `program`, waits for the end.
Interrupted RunAndBreak(const std::string& name, const std::string& program, int signal_to_send) {
  std::string out = FreshDir(name);
  std::string log = out + "/../" + name + ".out";
  int pid =
      SwarmsimInBackground("run " + TestScenario("long_hover.yaml") + " --quiet --out " + out, log);
  int victim = program.empty() ? -1 : ParticipantPid(program, out);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  auto fault_at = Clock::now();
  if (program.empty()) {
    ::kill(pid, signal_to_send);  // sh, netns-exec.sh and unshare each exec'ed: pid is swarmsim
  } else {
    EXPECT_GT(victim, 0);
    ::kill(victim, signal_to_send);
  }
  int code = Wait(pid);
  double seconds = std::chrono::duration<double>(Clock::now() - fault_at).count();
  if (signal_to_send == SIGSTOP && victim > 0) ::kill(victim, SIGKILL);
  return {out, code, seconds, ReadFile(log), nlohmann::json::parse(ReadFile(out + "/run.json"))};
}

// The run ended with `exit_code` within 5 s of the fault, and its log says `says`.
void ExpectStoppedSaying(const Interrupted& r, int exit_code, const std::string& says) {
  EXPECT_EQ(r.exit_code, exit_code) << r.log;
  EXPECT_LT(r.seconds_after_fault, 5.0);
  EXPECT_NE(r.log.find(says), std::string::npos) << r.log;
}

TEST(Failure, KilledParticipantStopsTheRunAndIsNamed) {
  Interrupted r = RunAndBreak("killed", "swarmsim-netsim", SIGKILL);
  ExpectStoppedSaying(r, 1, "swarmsim: run failed: netsim was killed by signal 9 (Killed)");
  EXPECT_NE(r.log.find("last lines of"), std::string::npos) << r.log;
  EXPECT_EQ(r.run["status"], "failed");
  EXPECT_EQ(r.run["failure"]["participant"], "netsim");
  EXPECT_GT(r.run["sim_time_s"].get<double>(), 1.0);
  ExpectReadableEvents(r.out);
}

TEST(Failure, HungParticipantStopsTheRunWithinFiveSeconds) {
  Interrupted r = RunAndBreak("hung", "swarmsim-engine", SIGSTOP);
  ExpectStoppedSaying(r, 1, "swarmsim: run failed: engine did not finish step");
  EXPECT_NE(r.log.find("within 2.0 s"), std::string::npos) << r.log;
  EXPECT_EQ(r.run["failure"]["participant"], "engine");
  ExpectReadableEvents(r.out);
}

TEST(Failure, InterruptStopsCleanly) {
  Interrupted r = RunAndBreak("interrupt", "", SIGINT);
  ExpectStoppedSaying(r, 130, "swarmsim: run interrupted: interrupted by Interrupt");
  EXPECT_EQ(r.run["status"], "interrupted");
}

TEST(BadInput, UnknownKeyIsRejectedWithFileAndLine) {
  std::string path = TestScenario("bad_unknown_key.yaml");
  CommandResult r = Swarmsim("run " + path + " --quiet --out " + FreshDir("bad"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, path +
                          ":4: uavs.colour: unknown key (allowed: count, layout, spacing_m, "
                          "center_m, heading_deg, clusters, positions_m)\n");
}

TEST(BadInput, EveryWrongValueIsReported) {
  std::string path = TestScenario("bad_types.yaml");
  CommandResult r = Swarmsim("validate " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, path + ":1: duration_s: expected a number, got 'soon'\n" + path +
                          ":3: cosim.step_ms: 0 is out of range [0.1, 1000]\n" + path +
                          ":7: modules[0].params.period_ms: -5 is out of range [1, 60000]\n");
}

TEST(Netsim, StandaloneRunsTheChannelWithoutTheOtherProcesses) {
  const std::string data = std::string(SWARMSIM_SOURCE_DIR) + "/netsim/test/data/";
  CommandResult r = Shell(std::string(SWARMSIM_BIN_DIR) + "/swarmsim-netsim standalone " + data +
                          "traffic.yaml " + data + "positions.csv --csv -");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("nodes 4  sim 2.000 s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\nkind,sender,receiver,"), std::string::npos) << r.output;
  CommandResult bad = Shell(std::string(SWARMSIM_BIN_DIR) + "/swarmsim-netsim standalone " + data +
                            "bad_traffic.yaml " + data + "positions.csv");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("swarmsim-netsim standalone: "), std::string::npos) << bad.output;
}

TEST(Docs, ScenarioReferenceIsCurrent) {
  CommandResult r = Swarmsim("schema");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, ReadFile(std::string(SWARMSIM_SOURCE_DIR) + "/docs/scenario.md"))
      << "docs/scenario.md is stale: regenerate it with `build/bin/swarmsim schema > "
         "docs/scenario.md`";
}

TEST(BadInput, ASetValueIsCheckedLikeTheFileAndNamedInItsError) {
  const std::string quickstart = std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/quickstart.yaml";
  CommandResult bad = Swarmsim("run --set uavs.count=abc " + quickstart + " --quiet");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.output, "--set uavs.count=abc: uavs.count: expected an integer, got 'abc'\n");
  CommandResult ok = Swarmsim("validate " + quickstart + " --set uavs.count=3 --set duration_s=20");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_EQ(ok.output, quickstart + ": valid (3 UAVs, 20 s, 1 module(s))\n");
}

TEST(Docs, RunHelpGivesTheDefaultOutputFolderItUses) {
  // The default is runs/<file stem> (cli/src/run_plan.cc OutputDir), as docs/outputs.md says.
  CommandResult r = Swarmsim("run --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("default: runs/<scenario file stem>"), std::string::npos) << r.output;
}

TEST(BadInput, ValidScenarioIsSummarised) {
  CommandResult r =
      Swarmsim("validate " + std::string(SWARMSIM_SOURCE_DIR) + "/scenarios/quickstart.yaml");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("valid (10 UAVs, 120 s, 1 module(s))"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace swarmsim::testing
