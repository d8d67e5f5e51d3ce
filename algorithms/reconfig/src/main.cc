// swarmsim-reconfig: the mid-air reconfiguration (thesis §7.1) as a participant process.
#include "swarmsim/agent/module_main.h"
#include "swarmsim/reconfig/descriptor.h"
#include "swarmsim/reconfig/host.h"

int main(int argc, char** argv) {
  return swarmsim::agent::ModuleMain(argc, argv, swarmsim::reconfig::Descriptor(),
                                     swarmsim::reconfig::MakeHost);
}
