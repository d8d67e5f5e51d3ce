#include "swarmsim/agent/module_main.h"

namespace swarmsim::agent {

int ModuleMain(int argc, char** argv, const scenario::ModuleDescriptor& descriptor,
               const HostFactory& make_host) {
  return cosim::ParticipantMain(argc, argv, descriptor.program,
                                [&make_host](const cosim::ParticipantContext& context) {
                                  return std::unique_ptr<cosim::Model>(make_host(context));
                                });
}

}  // namespace swarmsim::agent
