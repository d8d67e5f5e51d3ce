// swarmsim-heartbeat: the quick-start module as a participant process.
#include "swarmsim/agent/module_main.h"
#include "swarmsim/heartbeat/descriptor.h"
#include "swarmsim/heartbeat/host.h"

int main(int argc, char** argv) {
  return swarmsim::agent::ModuleMain(argc, argv, swarmsim::heartbeat::Descriptor(),
                                     swarmsim::heartbeat::MakeHost);
}
