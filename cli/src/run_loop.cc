#include "swarmsim/cli/run_loop.h"

#include <chrono>
#include <cstring>
#include <optional>

#include "swarmsim/cli/progress.h"
#include "swarmsim/cosim/chunked_transport.h"
#include "swarmsim/cosim/coordinator.h"
#include "swarmsim/cosim/cpu_placement.h"
#include "swarmsim/cosim/lcm_transport.h"
#include "swarmsim/cosim/lossy_transport.h"
#include "swarmsim/cosim/shm_transport.h"

namespace swarmsim::cli {

namespace {

using Clock = std::chrono::steady_clock;

// How often run.json is rewritten while the run goes (wall time), with the sim time
// reached; the outputs are flushed first, so that they hold at least as much.
constexpr std::chrono::seconds kReportPeriod{1};

// cosim.cpu_affinity: auto. The first call (first step) records where the work
// counters stand; 0.25 s later, and every 2 s after, the processes are placed by
// the work each participant did per step since the last look: its model time
// (READY busy_ns). The bus's own cost is left out: it is what pinning adds to,
// not what it can overlap.
class CpuPinning {
 public:
  explicit CpuPinning(const RunPlan& plan) : plan_(plan) {}

  void Update(const cosim::Coordinator& coordinator, std::int64_t steps) {
    const auto now = Clock::now();
    if (placement_ && now < next_look_) return;
    if (!placement_) {
      std::vector<cosim::LoadPlacement::Process> processes;
      for (const ParticipantPlan& p : plan_.participants) {
        processes.push_back({p.id, static_cast<pid_t>(coordinator.pids().at(p.id))});
      }
      placement_.emplace(std::move(processes), cosim::AllowedCpus());
      next_look_ = now + std::chrono::milliseconds(250);
    } else {
      next_look_ = now + std::chrono::seconds(2);
    }
    placement_->Update(coordinator.busy_ns(), steps);
  }

  // Process name -> CPU of every pinned process, the coordinator as "swarmsim".
  std::vector<std::pair<std::string, int>> Pinned() const {
    std::vector<std::pair<std::string, int>> cpus;
    if (!placement_) return cpus;
    for (std::size_t i = 0; i < placement_->placement().size(); ++i) {
      const int cpu = placement_->placement()[i];
      if (cpu >= 0) {
        cpus.emplace_back(i == 0 ? "swarmsim" : plan_.participants[i - 1].process.name, cpu);
      }
    }
    return cpus;
  }

 private:
  const RunPlan& plan_;
  std::optional<cosim::LoadPlacement> placement_;  // once every HELLO is in
  Clock::time_point next_look_;                    // when to look at the measured work again
};

}  // namespace

std::unique_ptr<cosim::Transport> MakeCoordinatorTransport(const RunPlan& plan) {
  std::unique_ptr<cosim::Transport> transport;
  if (plan.bus.kind == Bus::kLcm) {
    transport = std::make_unique<cosim::LcmTransport>(plan.bus.address,
                                                      cosim::LcmTransport::Role::kCoordinator);
  } else {
    cosim::ShmTransport::RemoveAbandoned();  // left by runs whose coordinator was killed
    transport = std::make_unique<cosim::ShmTransport>(
        plan.bus.address, cosim::ShmTransport::Role::kCoordinator,
        plan.bus_ring_bytes > 0 ? plan.bus_ring_bytes : cosim::ShmTransport::kDefaultRingBytes);
  }
  if (plan.bus_loss > 0) {
    transport = std::make_unique<cosim::LossyTransport>(std::move(transport), plan.bus_loss,
                                                        plan.run.seed, 0);
  }
  if (plan.bus.kind == Bus::kLcm)
    transport = cosim::WithChunking(std::move(transport), plan.bus_chunk_bytes);
  return transport;
}

void DriveRun(const RunPlan& plan, cosim::Transport& transport, Launcher& launcher,
              RunOutputs& outputs, RunReport& report, const LoopHooks& hooks) {
  cosim::Coordinator coordinator(plan.coordinator, transport);
  CpuPinning pinning(plan);
  Progress progress(plan.coordinator.end_ns, hooks.progress);
  auto next_report = Clock::now() + kReportPeriod;
  coordinator.on_step = [&](const cosim::Window& window, const cosim::Inputs& inputs) {
    outputs.OnStep(window, inputs);
    report.steps = window.step + 1;
    report.sim_time_ns = window.t_end_ns;
    progress.Update(window.t_end_ns);
    if (const auto now = Clock::now(); now >= next_report) {
      next_report = now + kReportPeriod;
      outputs.Flush();
      WriteRunJson(plan.files.run_json, report);
    }
    if (plan.pin_cpus) pinning.Update(coordinator, window.step + 1);
  };
  coordinator.on_poll = [&] {
    if (const int signal = hooks.pending_signal ? hooks.pending_signal() : 0; signal != 0) {
      throw cosim::RunFailure("", std::string("interrupted by ") + strsignal(signal));
    }
    if (std::optional<ChildExit> exit = launcher.Reap()) {
      throw cosim::RunFailure(exit->name, exit->name + " " + exit->how);
    }
  };
  const auto wall_start = Clock::now();
  // Stops the participants and finishes the outputs, whichever way the run ended.
  auto shut_down = [&] {
    progress.Finish();
    report.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    report.cpus = pinning.Pinned();
    coordinator.Stop([&] { return launcher.AllExited(); }, std::chrono::milliseconds(1000));
    launcher.TerminateAll(500);
    outputs.Finish();
    report.events = outputs.events_written();
    report.participant_metrics = outputs.metrics();
  };
  try {
    const cosim::RunResult result = coordinator.Run();
    report.ended_early = result.ended_early;
    for (ParticipantReport& p : report.participants) {
      const auto busy = result.busy_ns.find(p.id);
      p.busy_s = busy == result.busy_ns.end() ? 0.0 : NsToSeconds(busy->second);
    }
  } catch (const cosim::RunFailure& failure) {
    launcher.Kill(failure.participant);  // a hung participant would only delay the stop
    shut_down();
    throw;
  } catch (...) {
    shut_down();
    throw;
  }
  shut_down();
}

}  // namespace swarmsim::cli
