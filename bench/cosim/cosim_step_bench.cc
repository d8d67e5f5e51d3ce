// Wall time per lockstep step between real processes, over the shared-memory
// bus or LCM, against the number of participants and the payload each
// publishes per step.
//
//   bench-cosim [--transport shm|lcm] [--participants N] [--payload-bytes B] [--steps S]
//                        [--cpu-affinity auto|none]
//
// The processes are placed as `swarmsim run` places them (cosim.cpu_affinity;
// with auto, idle participants stay with the scheduler).
//
// Run the LCM case inside a private network namespace: bench/run-all.sh does.
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "swarmsim/cosim/chunked_transport.h"
#include "swarmsim/cosim/coordinator.h"
#include "swarmsim/cosim/cpu_placement.h"
#include "swarmsim/cosim/lcm_transport.h"
#include "swarmsim/cosim/shm_transport.h"
#include "swarmsim/metrics_t.hpp"

namespace {

using namespace swarmsim;

// Publishes `bytes` per step on DATA and reads everyone else's.
class PayloadModel : public cosim::Model {
 public:
  explicit PayloadModel(int bytes) : payload_(static_cast<std::size_t>(bytes), 'x') {}
  std::vector<std::string> Subscriptions() const override { return {"DATA"}; }
  void Step(const cosim::Window& window, const cosim::Inputs& inputs, cosim::Outbox& out) override {
    received_ += inputs.On("DATA").size();
    if (payload_.empty()) return;
    metrics_t m;
    m.name = "payload";
    m.json = payload_;
    out.Publish("DATA", window.t_begin_ns, m);
  }

 private:
  std::string payload_;
  std::size_t received_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lockstep cost per step"};
  int participants = 4, payload = 10240, steps = 5000;
  std::string transport_name = "shm", affinity = "auto";
  app.add_option("--transport", transport_name, "bus: shm or lcm")
      ->check(CLI::IsMember({"shm", "lcm"}));
  app.add_option("--participants", participants, "participant processes")->check(CLI::Range(1, 64));
  app.add_option("--payload-bytes", payload, "bytes each participant publishes per step")
      ->check(CLI::Range(0, 1 << 22));
  app.add_option("--steps", steps, "steps to time")->check(CLI::Range(10, 10'000'000));
  app.add_option("--cpu-affinity", affinity, "auto (as swarmsim run) or none")
      ->check(CLI::IsMember({"auto", "none"}));
  CLI11_PARSE(app, argc, argv);

  char run_id[16];
  std::snprintf(run_id, sizeof run_id, "b%07x", std::random_device{}() & 0xfffffff);
  const std::string url = "udpm://239.255.76.67:7669?ttl=0";
  const std::string segment = std::string("swarmsim-bench-") + run_id;
  const bool shm = transport_name == "shm";
  std::unique_ptr<cosim::Transport>
      transport;  // the coordinator's, created before the children open it
  if (shm)
    transport =
        std::make_unique<cosim::ShmTransport>(segment, cosim::ShmTransport::Role::kCoordinator);
  std::vector<pid_t> children;
  for (int i = 1; i <= participants; ++i) {
    pid_t pid = ::fork();
    if (pid == 0) {
      std::unique_ptr<cosim::Transport> own;
      if (shm) {
        own =
            std::make_unique<cosim::ShmTransport>(segment, cosim::ShmTransport::Role::kParticipant);
      } else {
        own = cosim::WithChunking(std::make_unique<cosim::LcmTransport>(url), 0);
      }
      PayloadModel model(payload);
      cosim::Participant participant({"p" + std::to_string(i), i, run_id}, *own);
      participant.Run(model);
      ::_exit(0);
    }
    children.push_back(pid);
  }
  if (!shm)
    transport = cosim::WithChunking(
        std::make_unique<cosim::LcmTransport>(url, cosim::LcmTransport::Role::kCoordinator), 0);
  cosim::CoordinatorOptions options;
  options.run_id = run_id;
  for (int i = 1; i <= participants; ++i)
    options.participants.push_back({i, "p" + std::to_string(i)});
  options.step_ns = 10'000'000;
  options.end_ns = static_cast<std::int64_t>(steps) * options.step_ns;
  options.end_when_done = false;
  cosim::Coordinator coordinator(options, *transport);
  std::chrono::steady_clock::time_point start;
  std::vector<cosim::LoadPlacement::Process> processes;
  for (int i = 1; i <= participants; ++i)
    processes.push_back({i, children[static_cast<std::size_t>(i - 1)]});
  cosim::LoadPlacement placement(std::move(processes), cosim::AllowedCpus());
  coordinator.on_step = [&](const cosim::Window& window, const cosim::Inputs&) {
    if (window.step == 0) start = std::chrono::steady_clock::now();         // exclude start-up
    if (affinity == "auto" && (window.step == 0 || window.step == 1000)) {  // as swarmsim run
      placement.Update(coordinator.busy_ns(), window.step + 1);
    }
  };
  coordinator.Run();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  coordinator.Stop(
      [&] {
        for (pid_t& pid : children) {
          if (pid > 0 && ::waitpid(pid, nullptr, WNOHANG) == pid) pid = -1;
        }
        return std::all_of(children.begin(), children.end(), [](pid_t p) { return p < 0; });
      },
      std::chrono::seconds(5));
  const bool pinned = std::any_of(placement.placement().begin(), placement.placement().end(),
                                  [](int c) { return c >= 0; });
  std::printf(
      "transport=%s cpu_affinity=%s%s participants=%d payload_bytes=%d steps=%d us_per_step=%.1f\n",
      transport_name.c_str(), affinity.c_str(), pinned ? "(pinned)" : "", participants, payload,
      steps, wall_s / (steps - 1) * 1e6);
  return 0;
}
