// swarmsim-muscop: MUSCOP with the resilience mechanism (thesis ch. 6) as a participant process.
#include "swarmsim/agent/module_main.h"
#include "swarmsim/muscop/descriptor.h"
#include "swarmsim/muscop/host.h"

int main(int argc, char** argv) {
  return swarmsim::agent::ModuleMain(argc, argv, swarmsim::muscop::Descriptor(),
                                     swarmsim::muscop::MakeHost);
}
