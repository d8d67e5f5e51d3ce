// swarmsim-netsim: the radio channel as a co-simulation participant, or on its
// own with `swarmsim-netsim standalone ...`.
#include <string_view>

#include "participant/standalone_command.h"
#include "swarmsim/cosim/participant_main.h"
#include "swarmsim/netsim/participant.h"

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "standalone") {
    return swarmsim::netsim::StandaloneCommand(argc - 1, argv + 1);
  }
  return swarmsim::cosim::ParticipantMain(
      argc, argv, "swarmsim-netsim", [](const swarmsim::cosim::ParticipantContext& context) {
        return swarmsim::netsim::MakeNetsimModel(context.scenario, context.out_dir + "/radio.csv");
      });
}
