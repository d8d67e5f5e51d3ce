// swarmsim-engine: the swarm's rigid-body physics as a co-simulation participant.
#include "swarmsim/cosim/participant_main.h"
#include "swarmsim/engine/participant.h"

int main(int argc, char** argv) {
  return swarmsim::cosim::ParticipantMain(
      argc, argv, "swarmsim-engine", [](const swarmsim::cosim::ParticipantContext& context) {
        return swarmsim::engine::MakeEngineModel(context.scenario);
      });
}
