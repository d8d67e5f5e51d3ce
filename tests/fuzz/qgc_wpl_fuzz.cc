// Fuzz target: a QGroundControl WPL mission file. Only std::invalid_argument may come out.
#include <cstdint>
#include <stdexcept>

#include "fuzz_input.h"
#include "swarmsim/muscop/mission.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmsim;
  static const geodesy::LocalFrame kFrame({39.4823, -0.3464, 0.0});
  try {
    (void)muscop::ParseQgcWpl(fuzz::AsText(data, size), kFrame, "fuzz.waypoints");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
