// swarmsim-netsim: the radio channel as a co-simulation participant.
#include "ideal_netsim.h"
#include "swarmsim/cosim/participant_main.h"

int main(int argc, char** argv) {
  return swarmsim::cosim::ParticipantMain(
      argc, argv, "swarmsim-netsim", [](const swarmsim::cosim::ParticipantContext& context) {
        const YAML::Node radio = context.scenario.resolved["radio"];
        auto latency_ns = static_cast<std::int64_t>(radio["latency_ms"].as<double>() * 1e6);
        return std::make_unique<swarmsim::netsim::IdealNetsim>(context.scenario.uav_count(), latency_ns,
                                                              context.out_dir + "/radio.csv");
      });
}
