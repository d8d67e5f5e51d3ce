#include "swarmsim/cosim/participant_main.h"

#include <sys/prctl.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>

#include "swarmsim/cosim/chunked_transport.h"
#include "swarmsim/cosim/lcm_transport.h"
#include "swarmsim/cosim/lossy_transport.h"
#include "swarmsim/cosim/shm_transport.h"

namespace swarmsim::cosim {

int ParticipantMain(int argc, char** argv, const std::string& program,
                    const ModelFactory& factory) {
  // A participant never outlives its coordinator.
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  CLI::App app{program + ": a swarmsim co-simulation participant, started by `swarmsim run`"};
  std::string url, shm_bus, run_id, name, scenario_path, out_dir;
  int id = 0, module_index = -1;
  double bus_loss = 0, timeout_s = 10;
  std::size_t chunk_bytes = 0;
  CLI::Option_group* bus = app.add_option_group("bus", "the run's bus: exactly one of");
  bus->add_option("--lcm-url", url, "LCM URL of the run's bus");
  bus->add_option("--shm-bus", shm_bus, "name of the run's shared-memory bus (in /dev/shm)");
  bus->require_option(1);
  app.add_option("--run-id", run_id, "run id carried by every channel")->required();
  app.add_option("--id", id, "participant id (>= 1)")->required()->check(CLI::PositiveNumber);
  app.add_option("--name", name, "participant name")->required();
  app.add_option("--scenario", scenario_path, "resolved scenario file")->required();
  app.add_option("--out", out_dir, "the run's output folder")->required();
  app.add_option("--module-index", module_index, "index of this module in `modules:`");
  app.add_option("--bus-loss", bus_loss, "drop this fraction of received bus messages (testing)")
      ->check(CLI::Range(0.0, 0.9));
  app.add_option("--bus-chunk-bytes", chunk_bytes,
                 "testing: LCM messages over this size travel in pieces [bytes] (default 256 KiB)")
      ->check(CLI::Range(std::size_t{1024}, std::size_t{1} << 30));
  app.add_option("--coordinator-timeout", timeout_s, "give up after this much silence [s]");
  CLI11_PARSE(app, argc, argv);
  try {
    ParticipantContext context{
        ParticipantOptions{name, id, run_id,
                           std::chrono::milliseconds(static_cast<long>(timeout_s * 1000))},
        scenario::LoadResolved(scenario_path), out_dir, module_index};
    std::unique_ptr<Model> model = factory(context);
    std::unique_ptr<Transport> transport;
    if (!shm_bus.empty()) {
      transport = std::make_unique<ShmTransport>(shm_bus, ShmTransport::Role::kParticipant);
    } else {
      transport = std::make_unique<LcmTransport>(url);
    }
    if (bus_loss > 0) {
      transport = std::make_unique<LossyTransport>(std::move(transport), bus_loss,
                                                   context.scenario.seed(), id);
    }
    if (shm_bus.empty()) transport = WithChunking(std::move(transport), chunk_bytes);
    Participant participant(context.options, *transport);
    participant.Run(*model);
    std::cerr << program << ": STOP after " << participant.steps_done() << " steps" << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << std::endl;
    return 1;
  }
}

}  // namespace swarmsim::cosim
