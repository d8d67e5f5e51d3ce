// swarmsim-netsim: the radio channel as a co-simulation participant, or on its
// own with `swarmsim-netsim standalone ...`.
#include <cmath>
#include <string_view>

#include "netsim_participant.h"
#include "standalone_command.h"
#include "swarmsim/cosim/participant_main.h"
#include "swarmsim/netsim/config_yaml.h"
#include "swarmsim/scenario/run_params.h"
#include "swarmsim/world/world.h"

namespace {

using namespace swarmsim::netsim;

Buildings LoadBuildings(const swarmsim::scenario::Scenario& scenario, const ChannelConfig& config) {
  using namespace swarmsim;
  const world::WorldParams params = world::WorldTable().Bind(scenario.resolved["world"]);
  const world::OriginParams origin = world::OriginTable().Bind(scenario.resolved["origin"]);
  return Buildings(world::LoadWorld(params, origin).buildings, config.buildings.grid_cell_m);
}

std::vector<RadioSwitch> RadioSwitches(const swarmsim::scenario::Scenario& scenario) {
  using namespace swarmsim;
  std::vector<RadioSwitch> switches;
  for (const scenario::FaultParams& f : scenario::FaultsOf(scenario)) {
    if (!scenario::IsRadioFault(f.kind)) continue;
    switches.push_back({SecondsToNs(f.at_s), f.uav, f.kind == scenario::FaultKind::kRadioOn});
  }
  return switches;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "standalone") {
    return swarmsim::netsim::StandaloneCommand(argc - 1, argv + 1);
  }
  return swarmsim::cosim::ParticipantMain(
      argc, argv, "swarmsim-netsim", [](const swarmsim::cosim::ParticipantContext& context) {
        const auto& scenario = context.scenario;
        ChannelConfig config =
            ParseChannelConfig(scenario.resolved["radio"], scenario.path + ": radio");
        auto network = std::make_unique<Network>(config, scenario.uav_count(), scenario.seed(),
                                                 LoadBuildings(scenario, config));
        return std::make_unique<NetsimParticipant>(
            std::move(network), std::string(ModelName(config.model)), RadioSwitches(scenario),
            context.out_dir + "/radio.csv");
      });
}
