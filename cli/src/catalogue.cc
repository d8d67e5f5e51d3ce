#include "swarmsim/cli/catalogue.h"

#include "swarmsim/cli/outputs_section.h"
#include "swarmsim/cli/python_module.h"
#include "swarmsim/engine/scenario_section.h"
#include "swarmsim/formation/ground_layout_section.h"
#include "swarmsim/heartbeat/descriptor.h"
#include "swarmsim/landing/descriptor.h"
#include "swarmsim/muscop/descriptor.h"
#include "swarmsim/netsim/scenario_section.h"
#include "swarmsim/reconfig/descriptor.h"
#include "swarmsim/scenario/run_params.h"
#include "swarmsim/takeoff/descriptor.h"
#include "swarmsim/world/world_params.h"

namespace swarmsim::cli {

const scenario::Catalogue& ScenarioCatalogue() {
  static const scenario::Catalogue* catalogue = [] {
    auto* c = new scenario::Catalogue;
    c->AddKeys(scenario::RunTable().schema())
        .AddSection("cosim", scenario::CosimTable().schema(), "co-simulation lockstep")
        .AddSection("origin", world::OriginTable().schema(),
                    "geodetic origin of the local ENU frame")
        .AddSection("uavs", formation::UavsTable().schema(), "the swarm on the ground")
        .AddSection("world", world::WorldTable().schema(),
                    "terrain and buildings, shared by engine and netsim")
        .AddSection("engine", engine::EngineSectionSchema(), "physics")
        .AddSection("radio", netsim::RadioSectionSchema(), "radio channel (netsim)")
        .AddSection("outputs", OutputsTable().schema(), "what the run writes")
        .AddList("faults", scenario::FaultTable().schema(),
                 "faults to inject (engine: motor, battery, GNSS; netsim: radio)")
        .AddCheck(scenario::CheckFaults)
        .AddResolver(formation::ResolveGroundPositions);
    for (const scenario::ModuleDescriptor* m :
         {&heartbeat::Descriptor(), &landing::Descriptor(), &muscop::Descriptor(),
          &PythonModuleDescriptor(), &reconfig::Descriptor(), &takeoff::Descriptor()}) {
      c->AddModule(*m);
    }
    return c;
  }();
  return *catalogue;
}

}  // namespace swarmsim::cli
