// The production bus: LCM over UDP multicast, restricted to one run's channels.
#pragma once

#include <memory>
#include <string>

#include "swarmsim/cosim/transport.h"

namespace swarmsim::cosim {

/// LCM transport for the channels of one run ("SWARMSIM/<run_id>/..."). Each process
/// subscribes only to what it reads, so that LCM's receive thread drops the rest
/// without waking the process.
///
/// Messages for the coordinator alone (HELLO, READY) travel on a second bus, the
/// URL's port + 1, that only the coordinator listens to: participants never wake
/// up for each other's READY, which halves the datagrams each step costs.
///
/// LCM has no flow control: messages larger than a receive buffer need the
/// ChunkedTransport around this one (chunked_transport.h).
class LcmTransport final : public Transport {
 public:
  /// Who listens on the second bus.
  enum class Role { kParticipant, kCoordinator };

  /// Kernel receive buffer asked for when the URL names none [bytes] (LCM's own default
  /// leaves net.core.rmem_default, 208 KiB on most hosts; the kernel caps it at rmem_max).
  static constexpr int kReceiveBufferBytes = 4 << 20;

  /// Opens `url` (e.g. "udpm://239.255.76.67:7667?ttl=0") and its port + 1. Throws
  /// std::runtime_error with the URL in the message if LCM cannot start.
  LcmTransport(const std::string& url, Role role = Role::kParticipant);
  ~LcmTransport() override;

  void Publish(std::string_view channel, std::span<const std::uint8_t> data) override;
  void SetHandler(Handler handler) override;
  /// HELLO and READY are taken from the coordinator's bus, everything else from the main one.
  void Subscribe(const std::string& channel) override;
  int Poll(std::chrono::microseconds timeout) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsim::cosim
