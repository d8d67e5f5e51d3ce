// Asking publishers for data messages that a manifest announced and that did not arrive.
#pragma once

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "swarmsim/cosim/inbox.h"
#include "swarmsim/cosim/transport.h"
#include "swarmsim/cosim_resend_t.hpp"

namespace swarmsim::cosim {

/// Publishes one RESEND per entry of `missing` (messages of `step`), as `requester`.
inline void RequestResend(Transport& transport, const std::string& prefix, std::int32_t requester,
                          std::int64_t step, const std::vector<Missing>& missing) {
  for (const Missing& m : missing) {
    cosim_resend_t request;
    request.requester = requester;
    request.sender = m.sender;
    request.step = step;
    request.channel = m.channel;
    request.n_seqs = static_cast<std::int32_t>(m.seqs.size());
    request.seqs = m.seqs;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(request.getEncodedSize()));
    request.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    transport.Publish(prefix + "RESEND", bytes);
  }
}

/// Waits `wait` between two requests: calls `poll(time left)` until `wait` has passed or
/// `done()`. One poll alone would return at the first message, and a requester hears its
/// own RESEND: it would ask again at once, flooding the publisher with requests.
template <class Poll, class Done>
void WaitBeforeAskingAgain(std::chrono::microseconds wait, Poll poll, Done done) {
  const auto until = std::chrono::steady_clock::now() + wait;
  do {
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(
        until - std::chrono::steady_clock::now());
    poll(std::max(left, std::chrono::microseconds(0)));
  } while (std::chrono::steady_clock::now() < until && !done());
}

/// Encodes LCM value `value` to bytes.
template <class T>
std::vector<std::uint8_t> Encode(const T& value) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(value.getEncodedSize()));
  value.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace swarmsim::cosim
