// The bus under the co-simulation: publish bytes on a channel, receive every
// message of the run. LCM in production (lcm_transport.h), an in-memory bus in
// unit tests (memory_transport.h), a loss injector around either (lossy_transport.h).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace swarmsim::cosim {

/// A message-oriented, possibly lossy, publish/subscribe bus.
class Transport {
 public:
  /// Called for every received message: full channel name and the encoded bytes,
  /// valid only during the call.
  using Handler = std::function<void(std::string_view channel, std::span<const std::uint8_t> data)>;

  virtual ~Transport() = default;

  /// Publishes `data` on the full channel name `channel`. Delivery is best effort.
  virtual void Publish(std::string_view channel, std::span<const std::uint8_t> data) = 0;

  /// Sets the function that receives the subscribed messages (replaces any earlier one).
  virtual void SetHandler(Handler handler) = 0;

  /// Asks for the messages of full channel name `channel` (an LCM regular expression).
  /// Transports may deliver more than was asked for; handlers filter.
  virtual void Subscribe(const std::string& channel) = 0;

  /// Waits at most `timeout` for a message, then dispatches every pending one to the
  /// handler. Returns the number dispatched (0 on timeout).
  virtual int Poll(std::chrono::microseconds timeout) = 0;

  /// Poll() for a caller that cannot progress before `control_messages` more
  /// lockstep control messages (STEP, READY, HELLO, RESEND) arrive: a transport
  /// may sleep until that many are published or `timeout` passes. Returns the
  /// number dispatched, as Poll() does.
  virtual int PollFor(std::chrono::microseconds timeout, int control_messages) {
    (void)control_messages;
    return Poll(timeout);
  }
};

}  // namespace swarmsim::cosim
