// The production bus: LCM over UDP multicast, restricted to one run's channels.
#pragma once

#include <memory>
#include <string>

#include "swarmsim/cosim/transport.h"

namespace swarmsim::cosim {

/// LCM transport receiving only the channels of one run ("SWARMSIM/<run_id>/...").
class LcmTransport final : public Transport {
 public:
  /// Opens `url` (e.g. "udpm://239.255.76.67:7667?ttl=0"). Throws std::runtime_error
  /// with the URL in the message if LCM cannot start.
  LcmTransport(const std::string& url, const std::string& run_id);
  ~LcmTransport() override;

  void Publish(std::string_view channel, std::span<const std::uint8_t> data) override;
  void SetHandler(Handler handler) override;
  int Poll(std::chrono::microseconds timeout) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsim::cosim
