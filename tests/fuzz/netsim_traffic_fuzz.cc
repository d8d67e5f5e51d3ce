// Fuzz target: the standalone netsim traffic description (YAML), with a fixed
// four-node positions file. Only std::invalid_argument and std::runtime_error
// (unreadable files) may come out.
#include <cstdint>
#include <stdexcept>

#include "fuzz_input.h"
#include "swarmsim/netsim/standalone.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string kPositions = "0,0,0,30\n1,40,0,30\n2,0,40,30\n3,40,40,30\n";
  const std::string positions = swarmsim::fuzz::AsFile(
      reinterpret_cast<const std::uint8_t*>(kPositions.data()), kPositions.size(), 1);
  try {
    (void)swarmsim::netsim::LoadStandaloneScenario(swarmsim::fuzz::AsFile(data, size), positions);
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
  }
  return 0;
}
