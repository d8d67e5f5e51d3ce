#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "swarmsim/cli/catalogue.h"
#include "swarmsim/cli/commands.h"
#include "swarmsim/cli/host.h"
#include "swarmsim/cli/launcher.h"
#include "swarmsim/cli/run_loop.h"
#include "swarmsim/cli/run_outputs.h"
#include "swarmsim/cli/run_summary.h"
#include "swarmsim/cosim/coordinator.h"

namespace swarmsim::cli {

namespace {

namespace fs = std::filesystem;

std::atomic<int> g_signal{0};

void OnSignal(int sig) { g_signal = sig; }

// Reports the failure in run.json and on stderr; the exit code.
int Fail(RunReport& report, const OutputFiles& files, const Launcher& launcher,
         const std::string& status, const std::string& who, const std::string& why) {
  report.status = status;
  report.failed_participant = who;
  report.failure = why;
  WriteRunJson(files.run_json, report);
  std::cerr << FailureSummary(report, files, who.empty() ? "" : launcher.Tail(who, 15));
  return status == "interrupted" ? 130 : 1;
}

// Carries out `plan`: the folder, the processes, the lockstep, the report; a completed
// run in which a condition of `fail_on` held exits with 3.
int Execute(const RunPlan& plan, RunReport& report, const std::vector<HealthCondition>& fail_on) {
  Launcher launcher;
  std::unique_ptr<RunOutputs> outputs;
  try {
    fs::create_directories(plan.files.logs_dir);
    for (const std::string& stale : plan.files.stale) fs::remove(stale);
    std::ofstream(plan.files.resolved_scenario) << scenario::ToYaml(plan.scenario);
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
  } catch (const std::exception& e) {
    launcher.TerminateAll(500);
    if (outputs) outputs->Finish();
    return Fail(report, plan.files, launcher, "failed", "", e.what());
  }
  report.status = "completed";
  WriteRunJson(plan.files.run_json, report);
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
    fs::create_directories(files.dir);
    return Fail(report, files, Launcher(), "failed", "", e.what());
  }
  RunReport report = StartReport(plan, options.scenario_path);
  return Execute(plan, report, options.fail_on);
}

}  // namespace swarmsim::cli
