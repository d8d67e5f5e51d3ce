// Fuzz target: the radio-message decoders of the modules (take-off, MUSCOP,
// reconfiguration), each given the whole input; a decoded message must encode again.
#include <cstdint>
#include <cstdlib>

#include "swarmsim/muscop/muscop_messages.h"
#include "swarmsim/reconfig/reconfig_messages.h"
#include "swarmsim/takeoff/takeoff_messages.h"

namespace {

template <class Message>
void Check(const std::optional<Message>& message) {
  if (message && Encode(*message).empty()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  Check(swarmsim::takeoff::Decode(bytes));
  Check(swarmsim::muscop::Decode(bytes));
  Check(swarmsim::reconfig::Decode(bytes));
  return 0;
}
