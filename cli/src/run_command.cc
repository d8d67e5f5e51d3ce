#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>

#include "swarmsim/cli/catalogue.h"
#include "swarmsim/cli/commands.h"
#include "swarmsim/cli/host.h"
#include "swarmsim/cli/launcher.h"
#include "swarmsim/cli/run_lock.h"
#include "swarmsim/cli/run_loop.h"
#include "swarmsim/cli/run_outputs.h"
#include "swarmsim/cli/run_summary.h"
#include "swarmsim/cosim/coordinator.h"

namespace swarmsim::cli {

namespace {

namespace fs = std::filesystem;

std::atomic<int> g_signal{0};

// Exit status of a run whose outputs could not be written (docs/outputs.md).
constexpr int kCannotWrite = 4;

void OnSignal(int sig) { g_signal = sig; }

// Room kept on the outputs' file system (OUT/.reserve, removed at the end of the run):
// when the disk fills up, it is freed so that run.json can still record the failure.
class DiskReserve {
 public:
  explicit DiskReserve(std::string path) : path_(std::move(path)) {
    constexpr off_t kBytes = 64 * 1024;  // a run.json with every participant's metrics
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return;
    (void)::posix_fallocate(fd, 0, kBytes);  // less room, or none: the run goes on anyway
    ::close(fd);
  }
  ~DiskReserve() { std::remove(path_.c_str()); }
  DiskReserve(const DiskReserve&) = delete;
  DiskReserve& operator=(const DiskReserve&) = delete;

 private:
  std::string path_;
};

// Reports the failure in run.json and on stderr; the exit code.
int Fail(RunReport& report, const OutputFiles& files, const Launcher& launcher,
         const std::string& status, const std::string& who, const std::string& why) {
  report.status = status;
  report.failed_participant = who;
  report.failure = why;
  try {
    WriteRunJson(files.run_json, report);
  } catch (const OutputError& e) {
    std::cerr << "swarmsim: " << e.what() << "\n";  // the last run.json written stays
  }
  std::cerr << FailureSummary(report, files, who.empty() ? "" : launcher.Tail(who, 15));
  return status == "interrupted" ? 130 : 1;
}

// Reports an output that could not be written: on stderr, and in run.json if it can
// still be written; the exit code.
int FailToWrite(RunReport& report, const OutputFiles& files, const OutputError& error,
                std::optional<DiskReserve>& reserve) {
  std::cerr << "swarmsim: " << error.what() << "\n";
  reserve.reset();  // the room for run.json
  report.status = "failed";
  report.failure = error.what();
  try {
    WriteRunJson(files.run_json, report);
  } catch (const OutputError&) {
    // The disk is full: the run.json written last stays, and says how far the run got.
  }
  std::cerr << "swarmsim: what was written so far is in " << files.dir << "\n";
  return kCannotWrite;
}

// Carries out `plan`: the folder, the processes, the lockstep, the report; a completed
// run in which a condition of `fail_on` held exits with 3.
int Execute(const RunPlan& plan, RunReport& report, const std::vector<HealthCondition>& fail_on) {
  Launcher launcher;
  std::unique_ptr<RunOutputs> outputs;
  std::optional<DiskReserve> reserve;
  try {
    fs::create_directories(plan.files.logs_dir);
    for (const std::string& stale : plan.files.stale) fs::remove(stale);
    reserve.emplace(plan.files.dir + "/.reserve");
    WriteFileAtomically(plan.files.resolved_scenario, scenario::ToYaml(plan.scenario));
    WriteRunJson(plan.files.run_json, report);
    std::unique_ptr<cosim::Transport> transport = MakeCoordinatorTransport(plan);
    for (const ParticipantPlan& p : plan.participants) launcher.Spawn(p.process);
    outputs = std::make_unique<RunOutputs>(plan.files, plan.outputs, plan.cosim.step_ns);
    LoopHooks hooks{[] { return g_signal.load(); },
                    ResolveProgressMode(plan.progress_mode, ::isatty(STDERR_FILENO) != 0)};
    DriveRun(plan, *transport, launcher, *outputs, report, hooks);
  } catch (const cosim::RunFailure& failure) {
    return Fail(report, plan.files, launcher, g_signal != 0 ? "interrupted" : "failed",
                failure.participant, failure.what());
  } catch (const OutputError& e) {
    launcher.TerminateAll(500);
    return FailToWrite(report, plan.files, e, reserve);
  } catch (const std::exception& e) {
    launcher.TerminateAll(500);
    try {
      if (outputs) outputs->Finish();
    } catch (const OutputError& write) {
      return FailToWrite(report, plan.files, write, reserve);
    }
    return Fail(report, plan.files, launcher, "failed", "", e.what());
  }
  report.status = "completed";
  try {
    WriteRunJson(plan.files.run_json, report);
  } catch (const OutputError& e) {
    return FailToWrite(report, plan.files, e, reserve);
  }
  reserve.reset();
  if (plan.progress) std::cout << CompletionSummary(report, plan.files) << std::flush;
  const std::optional<RunHealth> health = Health(report);
  const std::string held = health ? FailOnReport(*health, fail_on) : "";
  std::cerr << held;
  return held.empty() ? 0 : 3;
}

}  // namespace

int RunScenario(const RunOptions& options) {
  scenario::Scenario s;
  try {
    s = LoadScenario(options.scenario_path, options.sets);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  struct sigaction action {};
  action.sa_handler = OnSignal;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  // Nothing is written into the folder before its lock is held.
  std::optional<RunLock> lock;
  try {
    fs::create_directories(OutputDir(options));
    lock.emplace(OutputDir(options));
  } catch (const std::exception& e) {  // FolderInUse, OutputError, filesystem_error
    std::cerr << "swarmsim: " << e.what() << "\n";
    return dynamic_cast<const FolderInUse*>(&e) != nullptr ? 1 : kCannotWrite;
  }
  RunPlan plan;
  try {
    plan = PlanRun(s, options, HostEnvironment());
  } catch (const std::exception& e) {
    // A run that cannot be made still leaves a run.json saying why.
    OutputFiles files;
    files.dir = OutputDir(options);
    files.logs_dir = files.dir + "/logs";
    files.run_json = files.dir + "/run.json";
    RunReport report;
    report.scenario_path = options.scenario_path;
    report.scenario_name = scenario::RunTable().Bind(s.resolved).name;
    report.seed = options.seed.value_or(s.seed());
    report.uav_count = s.uav_count();
    return Fail(report, files, Launcher(), "failed", "", e.what());
  }
  RunReport report = StartReport(plan, options.scenario_path);
  return Execute(plan, report, options.fail_on);
}

}  // namespace swarmsim::cli
