#include "swarmsim/cosim/lossy_transport.h"

namespace swarmsim::cosim {

LossyTransport::LossyTransport(std::unique_ptr<Transport> inner, double drop_fraction,
                               std::uint64_t seed)
    : inner_(std::move(inner)), drop_fraction_(drop_fraction), rng_(seed) {}

void LossyTransport::Publish(std::string_view channel, std::span<const std::uint8_t> data) {
  inner_->Publish(channel, data);
}

void LossyTransport::SetHandler(Handler handler) {
  inner_->SetHandler([this, handler = std::move(handler)](std::string_view channel,
                                                          std::span<const std::uint8_t> data) {
    double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    if (u < drop_fraction_) {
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
