#include "swarmsim/cosim/lcm_transport.h"

#include <poll.h>

#include <algorithm>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <regex>
#include <stdexcept>

#include "swarmsim/interface/channels.h"

namespace swarmsim::cosim {

namespace {

// The URL of the coordinator's own bus: the same group on the next port.
std::string UpstreamUrl(const std::string& url) {
  static const std::regex kPort(R"(^(udpm://[^:/?]+:)(\d+)(.*)$)");
  std::smatch m;
  if (!std::regex_match(url, m, kPort)) {
    throw std::runtime_error("LCM URL " + url + " is not of the form udpm://GROUP:PORT[?options]");
  }
  return m[1].str() + std::to_string(std::stoi(m[2].str()) + 1) + m[3].str();
}

// `url` with a kernel receive buffer of kReceiveBufferBytes, or net.core.rmem_max if
// that is less (LCM warns on every start when the kernel gives less than it asked for),
// unless the URL names one.
std::string WithReceiveBuffer(const std::string& url) {
  if (url.find("recv_buf_size=") != std::string::npos) return url;
  long bytes = LcmTransport::kReceiveBufferBytes;
  long rmem_max = 0;
  if (std::ifstream("/proc/sys/net/core/rmem_max") >> rmem_max && rmem_max > 0) {
    bytes = std::min(bytes, rmem_max);
  }
  return url + (url.find('?') == std::string::npos ? "?" : "&") +
         "recv_buf_size=" + std::to_string(bytes);
}

bool IsUpstream(std::string_view channel) {
  return channel.ends_with(channels::kReady) || channel.ends_with(channels::kHello);
}

}  // namespace

struct LcmTransport::Impl {
  lcm::LCM down;  // STEP, RESEND and data: everyone listens
  lcm::LCM up;    // HELLO and READY: only the coordinator listens
  bool listens_up;
  Handler handler;

  // `url`: the downstream bus; the upstream one is on the next port (UpstreamUrl).
  Impl(const std::string& url, bool coordinator)
      : down(url), up(UpstreamUrl(url)), listens_up(coordinator) {}

  // LCM's callback. A plain function with a context pointer rather than a member
  // function: GCC's -fsanitize=vptr miscompiles the pointer-to-member call inside
  // LCM's member-function subscription (the handler object arrives as null), which made
  // every process of the sanitizer build crash on its first message.
  static void OnMessage(const lcm::ReceiveBuffer* buffer, const std::string& channel, Impl* self) {
    if (!self->handler) return;
    const auto* bytes = static_cast<const std::uint8_t*>(buffer->data);
    self->handler(channel, std::span<const std::uint8_t>(bytes, buffer->data_size));
  }

  // Subscribes `bus` to `channel`, delivering to OnMessage. Without LCM's default cap of
  // 30 queued messages per subscription: a process reads everything it subscribes to,
  // and a burst of pieces of a large message (chunked_transport.h) that arrives while it
  // computes would otherwise be dropped in part.
  void Listen(lcm::LCM& bus, const std::string& channel) {
    bus.subscribeFunction(channel, &Impl::OnMessage, this)->setQueueCapacity(0);
  }
};

LcmTransport::LcmTransport(const std::string& url, Role role)
    : impl_(std::make_unique<Impl>(WithReceiveBuffer(url), role == Role::kCoordinator)) {
  if (!impl_->down.good() || !impl_->up.good())
    throw std::runtime_error("cannot open the LCM bus at " + url);
}

void LcmTransport::Subscribe(const std::string& channel) {
  if (IsUpstream(channel)) {
    if (impl_->listens_up) impl_->Listen(impl_->up, channel);
  } else {
    impl_->Listen(impl_->down, channel);
  }
}

LcmTransport::~LcmTransport() = default;

void LcmTransport::Publish(std::string_view channel, std::span<const std::uint8_t> data) {
  lcm::LCM& bus = IsUpstream(channel) ? impl_->up : impl_->down;
  bus.publish(std::string(channel), data.data(), static_cast<unsigned>(data.size()));
}

void LcmTransport::SetHandler(Handler handler) { impl_->handler = std::move(handler); }

int LcmTransport::Poll(std::chrono::microseconds timeout) {
  // Participants never touch the second bus's receive side (asking LCM for its fd
  // would make it join the group and receive every READY).
  pollfd fds[2] = {{impl_->down.getFileno(), POLLIN, 0}, {-1, 0, 0}};
  if (impl_->listens_up) fds[1] = {impl_->up.getFileno(), POLLIN, 0};
  int timeout_ms = static_cast<int>((timeout.count() + 999) / 1000);
  int dispatched = 0;
  while (::poll(fds, 2, dispatched == 0 ? timeout_ms : 0) > 0) {
    bool any = false;
    if (fds[0].revents & POLLIN) any = impl_->down.handle() == 0;
    if (fds[1].revents & POLLIN) any = (impl_->up.handle() == 0) || any;
    if (!any) break;
    ++dispatched;
  }
  return dispatched;
}

}  // namespace swarmsim::cosim
