#include "swarmsim/agent/simulation_sections.h"

#include "swarmsim/engine/scenario_section.h"
#include "swarmsim/formation/ground_layout_section.h"
#include "swarmsim/netsim/channel_params.h"
#include "swarmsim/scenario/run_params.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::agent {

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
      .AddResolver(formation::ResolveGroundPositions);
}

}  // namespace swarmsim::agent
