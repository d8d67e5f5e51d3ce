// swarmsim-takeoff: the distributed take-off (thesis ch. 5) as a participant process.
#include "swarmsim/agent/module_main.h"
#include "swarmsim/takeoff/descriptor.h"
#include "swarmsim/takeoff/host.h"

int main(int argc, char** argv) {
  return swarmsim::agent::ModuleMain(argc, argv, swarmsim::takeoff::Descriptor(),
                                     swarmsim::takeoff::MakeHost);
}
