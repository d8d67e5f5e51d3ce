// Fuzz target: the standalone netsim positions file (CSV). Only
// std::invalid_argument and std::runtime_error may come out.
#include <cstdint>
#include <stdexcept>

#include "fuzz_input.h"
#include "swarmsim/netsim/standalone.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    int node_count = 0;
    (void)swarmsim::netsim::LoadPositionsCsv(swarmsim::fuzz::AsFile(data, size), &node_count);
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
  }
  return 0;
}
