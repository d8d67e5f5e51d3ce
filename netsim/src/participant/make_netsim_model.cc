// The channel model of a resolved scenario (swarmsim/netsim/participant.h).
#include "netsim_participant.h"
#include "swarmsim/netsim/config_yaml.h"
#include "swarmsim/netsim/participant.h"
#include "swarmsim/scenario/run_params.h"
#include "swarmsim/world/world.h"

namespace swarmsim::netsim {

namespace {

Buildings LoadBuildings(const scenario::Scenario& scenario, const ChannelConfig& config) {
  const world::WorldParams params = world::WorldTable().Bind(scenario.resolved["world"]);
  const world::OriginParams origin = world::OriginTable().Bind(scenario.resolved["origin"]);
  return Buildings(world::LoadWorld(params, origin).buildings, config.buildings.grid_cell_m);
}

std::vector<RadioSwitch> RadioSwitches(const scenario::Scenario& scenario) {
  std::vector<RadioSwitch> switches;
  for (const scenario::FaultParams& f : scenario::FaultsOf(scenario)) {
    if (!scenario::IsRadioFault(f.kind)) continue;
    switches.push_back({SecondsToNs(f.at_s), f.uav, f.kind == scenario::FaultKind::kRadioOn});
  }
  return switches;
}

}  // namespace

std::unique_ptr<cosim::Model> MakeNetsimModel(const scenario::Scenario& scenario,
                                              const std::string& radio_csv) {
  ChannelConfig config = ParseChannelConfig(scenario.resolved["radio"], scenario.path + ": radio");
  auto network = std::make_unique<Network>(config, scenario.uav_count(), scenario.seed(),
                                           LoadBuildings(scenario, config));
  return std::make_unique<NetsimParticipant>(std::move(network),
                                             ChannelModelNames().Name(config.model),
                                             RadioSwitches(scenario), radio_csv);
}

}  // namespace swarmsim::netsim
