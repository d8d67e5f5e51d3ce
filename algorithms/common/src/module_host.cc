#include "swarmsim/agent/module_host.h"

#include <utility>

namespace swarmsim::agent {

std::unique_ptr<AgentHost> ModuleHost(const cosim::ParticipantContext& context,
                                      const scenario::ModuleDescriptor& descriptor,
                                      std::vector<std::unique_ptr<Agent>> agents,
                                      AgentHost::Summary summary, bool camera) {
  auto host = std::make_unique<AgentHost>(
      context.options.name, std::move(agents), camera,
      scenario::AcceptedCommands(descriptor, context.scenario.resolved, context.module_entry()));
  host->SummariseWith(std::move(summary));
  return host;
}

}  // namespace swarmsim::agent
