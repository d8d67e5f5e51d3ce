#include "standalone_command.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "swarmsim/core/output_file.h"
#include "swarmsim/netsim/standalone.h"

namespace swarmsim::netsim {

int StandaloneCommand(int argc, char** argv) {
  CLI::App app{
      "swarmsim-netsim standalone: run the channel alone from positions and a traffic description"};
  std::string traffic, positions, csv;
  app.add_option("traffic", traffic, "traffic description YAML")->required();
  app.add_option("positions", positions, "positions CSV (node,x_m,y_m,z_m)")->required();
  app.add_option("--csv", csv, "write per-node and per-link statistics CSV here ('-' = stdout)");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto scenario = swarmsim::netsim::LoadStandaloneScenario(traffic, positions);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = swarmsim::netsim::RunStandalone(scenario);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double sim_s = NsToSeconds(scenario.duration_ns);
    std::printf("nodes %d  sim %.3f s  wall %.3f s  real-time factor %.2f\n", scenario.node_count,
                sim_s, wall_s, sim_s / wall_s);
    std::printf("transmissions %llu  deliveries %llu  events %llu (%.0f /s)  hash %016llx\n",
                static_cast<unsigned long long>(r.transmissions),
                static_cast<unsigned long long>(r.deliveries),
                static_cast<unsigned long long>(r.events), static_cast<double>(r.events) / wall_s,
                static_cast<unsigned long long>(r.delivery_hash));
    const auto sum = swarmsim::netsim::Summarize(r.statistics);
    std::printf(
        "sent %llu  delivered %llu  lost: range %llu sinr %llu rx_busy_tx %llu radio_off %llu "
        "queue_full %llu  mean delay %.1f us  busy %.3f\n",
        static_cast<unsigned long long>(sum.sent),
        static_cast<unsigned long long>(sum.rx.delivered),
        static_cast<unsigned long long>(sum.rx.lost_range),
        static_cast<unsigned long long>(sum.rx.lost_sinr),
        static_cast<unsigned long long>(sum.rx.lost_rx_busy_tx),
        static_cast<unsigned long long>(sum.rx.lost_radio_off),
        static_cast<unsigned long long>(sum.lost_queue_full), sum.mean_delay_us,
        sum.mean_busy_fraction);
    if (csv == "-") {
      swarmsim::netsim::WriteStatisticsCsv(std::cout, r.statistics);
    } else if (!csv.empty()) {
      std::ostringstream text;
      swarmsim::netsim::WriteStatisticsCsv(text, r.statistics);
      WriteOutputFile(csv, text.str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmsim-netsim standalone: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace swarmsim::netsim
