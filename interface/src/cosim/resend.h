// Asking publishers for data messages that a manifest announced and that did not arrive.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "swarmsim/cosim/inbox.h"
#include "swarmsim/cosim/retry_timer.h"
#include "swarmsim/cosim/transport.h"
#include "swarmsim/cosim_resend_t.hpp"

namespace swarmsim::cosim {

/// Publishes one RESEND per entry of `missing` (messages of `step`), as `requester`.
/// Returns the number of RESENDs published.
std::int64_t RequestResend(Transport& transport, const std::string& prefix, std::int32_t requester,
                           std::int64_t step, const std::vector<Missing>& missing);

/// How a requester waits for resent messages.
struct ResendWait {
  std::function<std::vector<Missing>()> missing;        ///< what is still missing
  std::function<void(std::chrono::microseconds)> poll;  ///< polls; must wake at data
  std::function<void(const Missing&)> give_up;          ///< throws, naming the entry
  std::chrono::milliseconds patience{3000};             ///< then give_up is called
};

/// Gets what `wait.missing()` lists of `step`: asks the publishers at once, then again
/// each time `timer` finds the answer overdue (a request or its answer was lost),
/// polling between. Returns the number of RESENDs published (0 if nothing was missing).
std::int64_t RecoverMissing(Transport& transport, const std::string& prefix, std::int32_t requester,
                            std::int64_t step, RetryTimer& timer, const ResendWait& wait);

/// Encodes LCM value `value` to bytes.
template <class T>
std::vector<std::uint8_t> Encode(const T& value) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(value.getEncodedSize()));
  value.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace swarmsim::cosim
