#include "swarmsim/agent/simulation_sections.h"

#include "swarmsim/engine/scenario_section.h"
#include "swarmsim/formation/ground_layout_section.h"
#include "swarmsim/netsim/channel_params.h"
#include "swarmsim/scenario/run_params.h"
#include "swarmsim/world/world.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::agent {

namespace {

// The world's files load as the engine and netsim load them at start (a DEM that parses,
// buildings with heights), so that validate refuses what run would.
void CheckWorldFiles(scenario::CheckContext& c) {
  const world::WorldParams params = world::WorldTable().Bind(c.resolved()["world"]);
  if (!params.dem.empty()) {
    try {
      world::LoadDem(params.dem, world::OriginTable().Bind(c.resolved()["origin"]).point());
    } catch (const std::exception& e) {
      c.Error("world.dem", e.what());
    }
  }
  if (!params.buildings.empty()) {
    world::WorldParams buildings_only = params;
    buildings_only.dem.clear();
    try {
      world::LoadWorld(buildings_only, world::OriginTable().Bind(c.resolved()["origin"]));
    } catch (const std::exception& e) {
      c.Error("world.buildings", e.what());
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
      .AddResolver(formation::ResolveGroundPositions);
}

}  // namespace swarmsim::agent
