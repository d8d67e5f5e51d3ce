#include "swarmsim/cosim/lossy_transport.h"

namespace swarmsim::cosim {

namespace {
// What the bus's stream draws (one purpose: the drops).
enum class BusPurpose : std::uint32_t { kDrop = 1 };
}  // namespace

LossyTransport::LossyTransport(std::unique_ptr<Transport> inner, double drop_fraction,
                               std::uint64_t seed, std::int32_t id)
    : inner_(std::move(inner)),
      drop_fraction_(drop_fraction),
      rng_(seed, StreamComponent::kBus, BusPurpose::kDrop, static_cast<std::uint64_t>(id)) {}

void LossyTransport::Publish(std::string_view channel, std::span<const std::uint8_t> data) {
  inner_->Publish(channel, data);
}

void LossyTransport::SetHandler(Handler handler) {
  inner_->SetHandler([this, handler = std::move(handler)](std::string_view channel,
                                                          std::span<const std::uint8_t> data) {
    if (rng_.Uniform() < drop_fraction_) {
      ++dropped_;
      return;
    }
    handler(channel, data);
  });
}

int LossyTransport::Poll(std::chrono::microseconds timeout) { return inner_->Poll(timeout); }

int LossyTransport::PollFor(std::chrono::microseconds timeout, int control_messages) {
  return inner_->PollFor(timeout, control_messages);
}

}  // namespace swarmsim::cosim
