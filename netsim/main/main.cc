// swarmsim-netsim: the radio channel as a co-simulation participant, or on its
// own with `swarmsim-netsim standalone ...`.
#include <cmath>
#include <string_view>

#include "netsim_participant.h"
#include "standalone_command.h"
#include "swarmsim/cosim/participant_main.h"
#include "swarmsim/netsim/config_yaml.h"
#include "swarmsim/netsim/geojson.h"

namespace {

using namespace swarmsim::netsim;

Buildings LoadBuildings(const swarmsim::scenario::Scenario& scenario, const ChannelConfig& config) {
  const YAML::Node world = scenario.resolved["world"];
  const std::string path = world["buildings"].as<std::string>();
  if (path.empty()) return {};
  GeoJsonOptions options;
  options.wgs84 = world["buildings_wgs84"].as<bool>();
  options.origin_lat_deg = scenario.resolved["origin"]["lat_deg"].as<double>();
  options.origin_lon_deg = scenario.resolved["origin"]["lon_deg"].as<double>();
  options.level_height_m = world["level_height_m"].as<double>();
  return Buildings(LoadGeoJsonBuildings(path, options), config.buildings.grid_cell_m);
}

std::vector<RadioSwitch> RadioSwitches(const swarmsim::scenario::Scenario& scenario) {
  std::vector<RadioSwitch> switches;
  for (const YAML::Node& f : scenario.resolved["faults"]) {
    const std::string kind = f["kind"].as<std::string>();
    if (kind != "radio_off" && kind != "radio_on") continue;
    switches.push_back({std::llround(f["at_s"].as<double>() * 1e9), f["uav"].as<int>(), kind == "radio_on"});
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
        ChannelConfig config = ParseChannelConfig(scenario.resolved["radio"], scenario.path + ": radio");
        auto network = std::make_unique<Network>(config, scenario.uav_count(), scenario.seed(),
                                                 LoadBuildings(scenario, config));
        return std::make_unique<NetsimParticipant>(std::move(network), std::string(ModelName(config.model)),
                                                   RadioSwitches(scenario), context.out_dir + "/radio.csv");
      });
}
