#include "run_command.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>

#include "launcher.h"
#include "progress.h"
#include "run_outputs.h"
#include "run_summary.h"
#include "swarmsim/cli/catalogue.h"
#include "swarmsim/cli/python_module.h"
#include "swarmsim/cosim/coordinator.h"
#include "swarmsim/cosim/cpu_placement.h"
#include "swarmsim/cosim/lcm_transport.h"
#include "swarmsim/cosim/lossy_transport.h"
#include "swarmsim/cosim/shm_transport.h"
#include "swarmsim/interface/channels.h"
#include "swarmsim/scenario/scenario.h"

namespace swarmsim::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::atomic<int> g_signal{0};

void OnSignal(int sig) { g_signal = sig; }

// A UDP port no socket on this host is bound to right now.
int FreeUdpPort() {
  int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  int port = 0;
  if (fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
    port = ntohs(addr.sin_port);
  }
  if (fd >= 0) ::close(fd);
  if (port == 0) throw std::runtime_error("cannot find a free UDP port for the bus");
  return port;
}

std::string NewRunId() {
  std::random_device device;
  char id[16];
  std::snprintf(id, sizeof id, "%08x", device());
  return id;
}

struct Participant {
  std::int32_t id;
  std::string name;
  std::string program;
  int module_index;  // -1 for engine and netsim
  bool finisher;
  std::vector<std::string> leading_args = {};  // before the usual flags (python modules)
};

std::vector<Participant> ParticipantsOf(const scenario::Scenario& s) {
  const std::string bin = ExecutableDir();
  std::vector<Participant> list{{1, "engine", bin + "/swarmsim-engine", -1, false},
                                {2, "netsim", bin + "/swarmsim-netsim", -1, false}};
  const YAML::Node modules = s.resolved["modules"];
  for (std::size_t i = 0; i < modules.size(); ++i) {
    const scenario::ModuleDescriptor& m =
        *ScenarioCatalogue().Module(modules[i]["module"].as<std::string>());
    Participant p{static_cast<std::int32_t>(3 + i), modules[i]["name"].as<std::string>(),
                  bin + "/" + m.program, static_cast<int>(i), true};
    if (m.launch) {
      const scenario::Launch launch = m.launch(modules[i], s.path, bin);
      p.program = launch.program;
      p.leading_args = launch.leading_args;
    }
    list.push_back(std::move(p));
  }
  return list;
}

// `cosim.transport`: shm and lcm as asked; auto is shm unless a Python module
// takes part (the Python package speaks LCM only).
bool UsesSharedMemory(const scenario::Scenario& s, const std::vector<Participant>& participants) {
  const std::string transport = s.resolved["cosim"]["transport"].as<std::string>();
  bool python = false;
  for (const Participant& p : participants) python = python || !p.leading_args.empty();
  if (transport == "shm" && python) {
    throw std::runtime_error(s.path +
                             ": cosim.transport: shm cannot carry a `module: python` participant "
                             "(the Python package speaks LCM); use auto or lcm");
  }
  return transport == "shm" || (transport == "auto" && !python);
}

// Everything one run needs while it goes.
class Run {
 public:
  Run(const RunOptions& options, scenario::Scenario scenario, std::string out_dir)
      : options_(options), scenario_(std::move(scenario)), out_dir_(std::move(out_dir)) {}

  int Execute();

 private:
  void Prepare();
  void Launch();
  void Drive();
  void Shutdown(cosim::Coordinator* coordinator);
  void UpdatePlacement(const cosim::Coordinator& coordinator, std::int64_t steps);
  int Fail(const std::string& status, const std::string& who, const std::string& why);
  void WriteSummary();

  RunOptions options_;
  scenario::Scenario scenario_;
  std::string out_dir_;
  std::string run_id_, url_;  // url_: LCM URL, empty on the shared-memory bus
  std::string shm_bus_;       // segment name of the shared-memory bus, empty on LCM
  std::vector<Participant> participants_;
  Launcher launcher_;
  std::unique_ptr<cosim::Transport> transport_;
  std::unique_ptr<RunOutputs> outputs_;
  RunReport report_;
  Clock::time_point wall_start_;
  bool stopping_ = false;
  std::optional<cosim::LoadPlacement>
      placement_;                     // cosim.cpu_affinity: auto, once every HELLO is in
  Clock::time_point next_placement_;  // when to look at the measured work again
};

// cosim.cpu_affinity: auto. The first call (first step) records where the work
// counters stand; 0.25 s later, and every 2 s after, the processes are placed by
// the work each participant did per step since the last look: its model time
// (READY busy_ns). The bus's own cost is left out: it is what pinning adds to,
// not what it can overlap.
void Run::UpdatePlacement(const cosim::Coordinator& coordinator, std::int64_t steps) {
  const auto now = Clock::now();
  if (placement_ && now < next_placement_) return;
  if (!placement_) {
    std::vector<cosim::LoadPlacement::Process> processes;
    for (const Participant& p : participants_) {
      processes.push_back({p.id, static_cast<pid_t>(coordinator.pids().at(p.id))});
    }
    placement_.emplace(std::move(processes), cosim::AllowedCpus());
    next_placement_ = now + std::chrono::milliseconds(250);
  } else {
    next_placement_ = now + std::chrono::seconds(2);
  }
  placement_->Update(coordinator.busy_ns(), steps);
}

void Run::Prepare() {
  fs::create_directories(out_dir_ + "/logs");
  for (const char* stale :
       {"run.json", "events.jsonl", "trajectories.csv", "radio.csv", "lcm.log"}) {
    fs::remove(out_dir_ + "/" + stale);
  }
  const std::string resolved_path = out_dir_ + "/scenario.resolved.yaml";
  std::ofstream(resolved_path) << scenario::ToYaml(scenario_);
  run_id_ = NewRunId();
  participants_ = ParticipantsOf(scenario_);
  if (UsesSharedMemory(scenario_, participants_)) {
    shm_bus_ = "swarmsim-" + run_id_;
    report_.bus = "shm://" + shm_bus_;
  } else {
    // SWARMSIM_LCM_PORT pins the port (runs then share a multicast group; the run id keeps them
    // apart).
    const char* pinned = std::getenv("SWARMSIM_LCM_PORT");
    const int port = pinned ? std::stoi(pinned) : FreeUdpPort();
    url_ = "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
    report_.bus = url_;
  }
  report_.scenario_path = options_.scenario_path;
  report_.scenario_name = scenario_.resolved["name"].as<std::string>();
  report_.run_id = run_id_;
  report_.seed = scenario_.seed();
  report_.uav_count = scenario_.uav_count();
  report_.step_s = static_cast<double>(scenario_.step_ns()) * 1e-9;
  for (const Participant& p : participants_)
    report_.participants.push_back({p.id, p.name, p.program, 0});
  WriteSummary();
}

void Run::Launch() {
  if (shm_bus_.empty()) {
    transport_ =
        std::make_unique<cosim::LcmTransport>(url_, cosim::LcmTransport::Role::kCoordinator);
  } else {
    cosim::ShmTransport::RemoveAbandoned();  // left by runs whose coordinator was killed
    transport_ =
        std::make_unique<cosim::ShmTransport>(shm_bus_, cosim::ShmTransport::Role::kCoordinator);
  }
  if (options_.bus_loss > 0) {
    transport_ = std::make_unique<cosim::LossyTransport>(std::move(transport_), options_.bus_loss,
                                                         scenario_.seed(), 0);
  }
  const double timeout_s = scenario_.resolved["cosim"]["timeout_s"].as<double>();
  for (const Participant& p : participants_) {
    ChildSpec spec{p.name, p.program, p.leading_args, out_dir_ + "/logs/" + p.name + ".log"};
    spec.args.insert(
        spec.args.end(),
        {shm_bus_.empty() ? "--lcm-url" : "--shm-bus", shm_bus_.empty() ? url_ : shm_bus_,
         "--run-id", run_id_, "--id", std::to_string(p.id), "--name", p.name, "--scenario",
         out_dir_ + "/scenario.resolved.yaml", "--out", out_dir_, "--coordinator-timeout",
         std::to_string(std::max(10.0, 2.5 * timeout_s))});
    if (p.module_index >= 0) {
      spec.args.push_back("--module-index");
      spec.args.push_back(std::to_string(p.module_index));
    }
    if (options_.bus_loss > 0) {
      spec.args.push_back("--bus-loss");
      spec.args.push_back(std::to_string(options_.bus_loss));
    }
    launcher_.Spawn(spec);
  }
}

void Run::Drive() {
  cosim::CoordinatorOptions co;
  co.run_id = run_id_;
  std::map<std::int32_t, std::string> names{{0, "swarmsim"}};
  for (const Participant& p : participants_) {
    co.participants.push_back({p.id, p.name, p.finisher});
    names[p.id] = p.name;
  }
  const YAML::Node cosim = scenario_.resolved["cosim"];
  co.step_ns = scenario_.step_ns();
  co.end_ns = scenario_.duration_ns();
  co.end_when_done = cosim["end_when_done"].as<bool>();
  co.participant_timeout =
      std::chrono::milliseconds(std::llround(cosim["timeout_s"].as<double>() * 1000));
  co.startup_timeout =
      std::chrono::milliseconds(std::llround(cosim["startup_timeout_s"].as<double>() * 1000));
  co.realtime_factor = options_.realtime_factor;
  const YAML::Node out = scenario_.resolved["outputs"];
  const bool lcm_log = out["lcm_log"].as<bool>();
  co.observe_all = lcm_log;
  co.observe = {std::string(channels::kEvents), std::string(channels::kSwarmState),
                std::string(channels::kMetrics)};
  outputs_ = std::make_unique<RunOutputs>(out_dir_, out["trajectory_rate_hz"].as<double>(), lcm_log,
                                          names, co.step_ns);

  cosim::Coordinator coordinator(co, *transport_);
  const bool cpu_affinity = cosim["cpu_affinity"].as<std::string>() == "auto";
  Progress progress(co.end_ns, !options_.quiet && ::isatty(STDERR_FILENO));
  coordinator.on_step = [&](const cosim::Window& window, const cosim::Inputs& inputs) {
    outputs_->OnStep(window, inputs);
    report_.steps = window.step + 1;
    report_.sim_time_s = static_cast<double>(window.t_end_ns) * 1e-9;
    progress.Update(window.t_end_ns);
    if (cpu_affinity) UpdatePlacement(coordinator, window.step + 1);
  };
  coordinator.on_poll = [&] {
    if (g_signal != 0)
      throw cosim::RunFailure("", std::string("interrupted by ") + strsignal(g_signal));
    if (auto exit = launcher_.Reap()) {
      throw cosim::RunFailure(exit->name, exit->name + " " + exit->how);
    }
  };
  wall_start_ = Clock::now();
  try {
    cosim::RunResult result = coordinator.Run();
    progress.Finish();
    report_.ended_early = result.ended_early;
    for (ParticipantReport& p : report_.participants) {
      p.busy_s = static_cast<double>(result.busy_ns[p.id]) * 1e-9;
    }
  } catch (const cosim::RunFailure& failure) {
    progress.Finish();
    launcher_.Kill(failure.participant);  // a hung participant would only delay the stop
    Shutdown(&coordinator);
    throw;
  } catch (...) {
    progress.Finish();
    Shutdown(&coordinator);
    throw;
  }
  Shutdown(&coordinator);
}

void Run::Shutdown(cosim::Coordinator* coordinator) {
  if (stopping_) return;
  stopping_ = true;
  report_.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start_).count();
  if (placement_) {
    for (std::size_t i = 0; i < placement_->placement().size(); ++i) {
      const int cpu = placement_->placement()[i];
      if (cpu >= 0) report_.cpus.emplace_back(i == 0 ? "swarmsim" : participants_[i - 1].name, cpu);
    }
  }
  coordinator->Stop([&] { return launcher_.AllExited(); }, std::chrono::milliseconds(1000));
  launcher_.TerminateAll(500);
  outputs_->Finish();
  report_.events = outputs_->events_written();
  report_.participant_metrics = outputs_->metrics();
}

void Run::WriteSummary() { WriteRunJson(out_dir_ + "/run.json", report_); }

int Run::Fail(const std::string& status, const std::string& who, const std::string& why) {
  report_.status = status;
  report_.failed_participant = who;
  report_.failure = why;
  WriteSummary();
  std::cerr << "swarmsim: run " << status << ": " << why << "\n";
  if (!who.empty()) {
    std::cerr << "swarmsim: last lines of " << out_dir_ << "/logs/" << who << ".log:\n"
              << launcher_.Tail(who, 15);
  }
  std::cerr << "swarmsim: what was written so far is in " << out_dir_ << "\n";
  return status == "interrupted" ? 130 : 1;
}

int Run::Execute() {
  try {
    Prepare();
    Launch();
    Drive();
  } catch (const cosim::RunFailure& failure) {
    return Fail(g_signal != 0 ? "interrupted" : "failed", failure.participant, failure.what());
  } catch (const std::exception& e) {
    launcher_.TerminateAll(500);
    if (outputs_) outputs_->Finish();
    return Fail("failed", "", e.what());
  }
  report_.status = "completed";
  WriteSummary();
  if (!options_.quiet) {
    const double rtf = report_.wall_time_s > 0 ? report_.sim_time_s / report_.wall_time_s : 0;
    std::printf("swarmsim: %d UAVs, %.1f s simulated in %.2f s (%.1fx real time)%s\n",
                report_.uav_count, report_.sim_time_s, report_.wall_time_s, rtf,
                report_.ended_early ? ", every module done" : "");
    std::printf(
        "swarmsim: outputs in %s/ (run.json, events.jsonl, trajectories.csv, radio.csv%s)\n",
        out_dir_.c_str(), scenario_.resolved["outputs"]["lcm_log"].as<bool>() ? ", lcm.log" : "");
  }
  return 0;
}

}  // namespace

int RunScenario(const RunOptions& options) {
  scenario::Scenario s;
  try {
    s = ScenarioCatalogue().Load(options.scenario_path);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  if (options.seed) s.resolved["seed"] = *options.seed;
  if (!options.transport.empty()) s.resolved["cosim"]["transport"] = options.transport;
  if (!options.cpu_affinity.empty()) s.resolved["cosim"]["cpu_affinity"] = options.cpu_affinity;
  std::string out = options.out_dir.empty()
                        ? "runs/" + fs::path(options.scenario_path).stem().string()
                        : options.out_dir;
  struct sigaction action {};
  action.sa_handler = OnSignal;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  Run run(options, std::move(s), out);
  return run.Execute();
}

int DelegateToPython(int argc, char** argv) {
  try {
    const std::string python = cli::PythonInterpreter(ExecutableDir());
    std::vector<std::string> args{python, "-m", "swarmsim"};
    for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
    std::vector<char*> cargs;
    for (std::string& a : args) cargs.push_back(a.data());
    cargs.push_back(nullptr);
    ::execv(python.c_str(), cargs.data());
    std::cerr << "swarmsim: cannot start " << python << ": " << std::strerror(errno) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "swarmsim: " << e.what() << "\n";
  }
  return 2;
}

int ValidateScenario(const std::string& scenario_path, bool print_resolved) {
  try {
    scenario::Scenario s = ScenarioCatalogue().Load(scenario_path);
    if (print_resolved) {
      std::cout << scenario::ToYaml(s);
    } else {
      std::cout << scenario_path << ": valid (" << s.uav_count() << " UAVs, "
                << s.resolved["duration_s"].as<double>() << " s, " << s.resolved["modules"].size()
                << " module(s))\n";
    }
    return 0;
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

}  // namespace swarmsim::cli
