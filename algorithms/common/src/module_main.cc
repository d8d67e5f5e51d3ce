#include "swarmsim/agent/module_main.h"

namespace swarmsim::agent {

int ModuleMain(int argc, char** argv, const std::string& program, const HostFactory& make_host) {
  return cosim::ParticipantMain(argc, argv, program,
                                [&make_host](const cosim::ParticipantContext& context) {
                                  return std::unique_ptr<cosim::Model>(make_host(context));
                                });
}

}  // namespace swarmsim::agent
