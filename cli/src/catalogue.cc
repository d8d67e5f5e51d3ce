#include "swarmsim/cli/catalogue.h"

#include <iostream>

#include "swarmsim/agent/simulation_sections.h"
#include "swarmsim/cli/outputs_section.h"
#include "swarmsim/cli/python_module.h"
#include "swarmsim/heartbeat/descriptor.h"
#include "swarmsim/landing/descriptor.h"
#include "swarmsim/muscop/descriptor.h"
#include "swarmsim/reconfig/descriptor.h"
#include "swarmsim/scenario/overrides.h"
#include "swarmsim/takeoff/descriptor.h"

namespace swarmsim::cli {

const scenario::Catalogue& ScenarioCatalogue() {
  static const scenario::Catalogue* catalogue = [] {
    auto* c = new scenario::Catalogue;
    agent::AddSimulationSections(*c);
    c->AddSection("outputs", OutputsTable().schema(), "what the run writes").AddCheck(CheckOutputs);
    for (const scenario::ModuleDescriptor* m :
         {&heartbeat::Descriptor(), &landing::Descriptor(), &muscop::Descriptor(),
          &PythonModuleDescriptor(), &reconfig::Descriptor(), &takeoff::Descriptor()}) {
      c->AddModule(*m);
    }
    return c;
  }();
  return *catalogue;
}

scenario::Scenario LoadScenario(const std::string& path, const std::vector<std::string>& sets) {
  std::vector<scenario::Override> overrides;
  overrides.reserve(sets.size());
  for (const std::string& text : sets) overrides.push_back(scenario::ParseOverride(text));
  scenario::Scenario s = ScenarioCatalogue().Load(path, overrides);
  for (const std::string& warning : s.warnings) std::cerr << warning << "\n";
  return s;
}

}  // namespace swarmsim::cli
