#include "swarmsim/cosim/lcm_transport.h"

#include <poll.h>

#include <lcm/lcm-cpp.hpp>
#include <stdexcept>

#include "swarmsim/interface/channels.h"

namespace swarmsim::cosim {

struct LcmTransport::Impl {
  lcm::LCM lcm;
  Handler handler;

  explicit Impl(const std::string& url) : lcm(url) {}

  void OnMessage(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    if (!handler) return;
    const auto* bytes = static_cast<const std::uint8_t*>(buffer->data);
    handler(channel, std::span<const std::uint8_t>(bytes, buffer->data_size));
  }
};

LcmTransport::LcmTransport(const std::string& url, const std::string& run_id)
    : impl_(std::make_unique<Impl>(url)) {
  if (!impl_->lcm.good()) throw std::runtime_error("cannot open the LCM bus at " + url);
  impl_->lcm.subscribe(channels::Prefix(run_id) + ".*", &Impl::OnMessage, impl_.get());
}

LcmTransport::~LcmTransport() = default;

void LcmTransport::Publish(std::string_view channel, std::span<const std::uint8_t> data) {
  impl_->lcm.publish(std::string(channel), data.data(), static_cast<unsigned>(data.size()));
}

void LcmTransport::SetHandler(Handler handler) { impl_->handler = std::move(handler); }

int LcmTransport::Poll(std::chrono::microseconds timeout) {
  pollfd fd{impl_->lcm.getFileno(), POLLIN, 0};
  int timeout_ms = static_cast<int>((timeout.count() + 999) / 1000);
  int dispatched = 0;
  while (::poll(&fd, 1, dispatched == 0 ? timeout_ms : 0) > 0 && (fd.revents & POLLIN)) {
    if (impl_->lcm.handle() != 0) break;
    ++dispatched;
  }
  return dispatched;
}

}  // namespace swarmsim::cosim
