// Fault injection: drops a fixed fraction of received messages, to test that
// no loss can hang a run or change its result.
#pragma once

#include <memory>

#include "swarmsim/core/random.h"
#include "swarmsim/cosim/transport.h"

namespace swarmsim::cosim {

/// Wraps another transport and drops each received message with probability `drop_fraction`.
class LossyTransport final : public Transport {
 public:
  /// `inner` is owned; the drops come from stream (`seed`, bus, participant `id`), so the
  /// pattern is repeatable.
  LossyTransport(std::unique_ptr<Transport> inner, double drop_fraction, std::uint64_t seed,
                 std::int32_t id);

  void Publish(std::string_view channel, std::span<const std::uint8_t> data) override;
  void SetHandler(Handler handler) override;
  void Subscribe(const std::string& channel) override { inner_->Subscribe(channel); }
  int Poll(std::chrono::microseconds timeout) override;
  int PollFor(std::chrono::microseconds timeout, int control_messages) override;

  /// Messages dropped so far.
  std::int64_t dropped() const { return dropped_; }

 private:
  std::unique_ptr<Transport> inner_;
  double drop_fraction_;
  RandomStream rng_;
  std::int64_t dropped_ = 0;
};

}  // namespace swarmsim::cosim
