// `ideal` and `range`: no medium, a fixed latency. Every frame reaches every
// other radio (`range`: within range_m, 3-D, taken when it is sent) after the
// latency; a receiver whose radio is off when it arrives loses it.
#pragma once

#include "channel.h"

namespace swarmsim::netsim {

// The ideal and range models.
class LatencyChannel final : public Channel {
 public:
  // Delivers within `range_m` (+inf for ideal) after `latency_ns`.
  LatencyChannel(Kernel& kernel, TimeNs latency_ns, double range_m);

  void Enqueue(TimeNs t_ns, int node, std::uint32_t frame) override;
  void SetRadio(TimeNs t_ns, int node, bool on) override;
  void Handle(TimeNs t_ns, const Event& event) override;
  std::size_t MaxPayloadBytes() const override { return 65507; }  // largest UDP payload
  double CullingRangeM() const override { return range_m_; }

 private:
  Kernel& kernel_;
  TimeNs latency_ns_;
  double range_m_;
  std::vector<char> radio_on_;  // per node
};

}  // namespace swarmsim::netsim
