#include "swarmsim/agent/simulation_sections.h"

#include "swarmsim/engine/scenario_section.h"
#include "swarmsim/formation/ground_layout_section.h"
#include "swarmsim/netsim/channel_params.h"
#include "swarmsim/scenario/run_params.h"
#include "swarmsim/world/footprint.h"
#include "swarmsim/world/world.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::agent {

namespace {

// The terrain loads as the engine loads it at start, so that validate refuses what run would.
void CheckWorldFiles(scenario::CheckContext& c) {
  const world::WorldParams params = world::WorldTable().Bind(c.resolved()["world"]);
  if (!params.dem.empty()) {
    try {
      world::LoadDem(params.dem, world::OriginTable().Bind(c.resolved()["origin"]).point());
    } catch (const std::exception& e) {
      c.Error("world.dem", e.what());
    }
  }
}

// The buildings load as the engine and netsim load them at start (heights, or a default
// for those without), and no UAV starts inside a footprint (the engine stands every UAV
// on the terrain, whatever its z, and cannot resolve that contact). A resolver, to run
// after the ground positions are computed.
void CheckBuildings(scenario::CheckContext& c) {
  world::WorldParams params = world::WorldTable().Bind(c.resolved()["world"]);
  if (params.buildings.empty()) return;
  params.dem.clear();
  world::World w;
  try {
    w = world::LoadWorld(params, world::OriginTable().Bind(c.resolved()["origin"]));
  } catch (const std::exception& e) {
    c.Error("world.buildings", e.what());
    return;
  }
  if (w.heights.from_default > 0) {
    c.Warning("world.default_building_height_m",
              std::to_string(w.heights.from_default) + " of " + std::to_string(w.heights.total()) +
                  " buildings in " + params.buildings +
                  " have no height or building:levels; they stand " +
                  params::ShortestText(params.default_building_height_m) + " m tall");
  }
  const YAML::Node positions = c.resolved()["uavs"]["positions_m"];
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec2 p(positions[i][0].as<double>(), positions[i][1].as<double>());
    for (std::size_t b = 0; b < w.buildings.size(); ++b) {
      if (world::InFootprint(w.buildings[b], p)) {
        c.Error("uavs.positions_m", "UAV " + std::to_string(i) + " starts inside building " +
                                        std::to_string(b) + " of " + params.buildings);
        break;
      }
    }
  }
}

}  // namespace

void AddSimulationSections(scenario::Catalogue& catalogue) {
  catalogue.AddKeys(scenario::RunTable().schema())
      .AddSection("cosim", scenario::CosimTable().schema(), "co-simulation lockstep")
      .AddSection("origin", world::OriginTable().schema(), "geodetic origin of the local ENU frame")
      .AddSection("uavs", formation::UavsTable().schema(), "the swarm on the ground")
      .AddSection("world", world::WorldTable().schema(),
                  "terrain and buildings, shared by engine and netsim")
      .AddSection("engine", engine::EngineTable().schema(), "physics")
      .AddSection("radio", netsim::ChannelTable().schema(), "radio channel (netsim)")
      .AddList("faults", scenario::FaultTable().schema(),
               "faults to inject (engine: motor, battery, GNSS; netsim: radio)")
      .AddCheck(scenario::CheckFaults)
      .AddCheck(CheckWorldFiles)
      .AddResolver(formation::ResolveGroundPositions)
      .AddResolver(CheckBuildings);
}

}  // namespace swarmsim::agent
