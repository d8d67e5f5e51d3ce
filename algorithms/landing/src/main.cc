// swarmsim-landing: vision landing (the thesis §8) as a participant process.
#include "swarmsim/agent/module_main.h"
#include "swarmsim/landing/descriptor.h"
#include "swarmsim/landing/host.h"

int main(int argc, char** argv) {
  return swarmsim::agent::ModuleMain(argc, argv, swarmsim::landing::Descriptor(),
                                     swarmsim::landing::MakeHost);
}
