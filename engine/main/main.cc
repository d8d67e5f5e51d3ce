// swarmsim-engine: the swarm's rigid-body physics as a co-simulation participant.
#include "engine_config_from_scenario.h"
#include "engine_participant.h"
#include "swarmsim/cosim/participant_main.h"

int main(int argc, char** argv) {
  return swarmsim::cosim::ParticipantMain(
      argc, argv, "swarmsim-engine", [](const swarmsim::cosim::ParticipantContext& context) {
        using namespace swarmsim::engine;
        EngineConfig config = EngineConfigFromScenario(context.scenario);
        std::vector<UavSpec> uavs = UavSpecsFromScenario(context.scenario);
        return std::make_unique<EngineParticipant>(
            std::make_unique<Swarm>(config, uavs, context.scenario.seed()));
      });
}
