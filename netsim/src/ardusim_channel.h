// `ardusim_80211a`: ArduSim's channel (thesis §3.4). ArduSim's airtime at
// 6 Mb/s, a loss probability a d^2 + b d drawn per frame and receiver (100 %
// beyond max_range_m), optional carrier sensing (a sender waits while a node in
// range transmits; exact, where ArduSim polls every 1 ms) and collision
// detection (frames overlapping at a receiver are both lost), a receive buffer
// of rx_buffer_bytes and a sender queue of queue_packets. Half duplex; no
// propagation delay.
#pragma once

#include <deque>
#include <vector>

#include "channel.h"

namespace swarmsim::netsim {

// The ardusim_80211a model.
class ArdusimChannel final : public Channel {
 public:
  ArdusimChannel(Kernel& kernel, const ArdusimParams& params);

  void Enqueue(TimeNs t_ns, int node, std::uint32_t frame) override;
  void SetRadio(TimeNs t_ns, int node, bool on) override;
  void Handle(TimeNs t_ns, const Event& event) override;
  std::size_t MaxPayloadBytes() const override { return 1472; }  // ArduSim's largest UDP payload
  double CullingRangeM() const override { return params_.max_range_m; }

 private:
  // A frame's time on the air at one receiver.
  struct Airtime {
    std::uint64_t uid;        // frame uid
    TimeNs start_ns, end_ns;  // on the air
  };
  // What one radio does.
  struct Node {
    bool radio_on = true;
    std::deque<std::uint32_t> queue;  // frames waiting, head first
    EventHandle access;               // pending kArdusimTry
    bool transmitting = false;
    TimeNs last_tx_start_ns = -1, last_tx_end_ns = -1;  // its last transmission (half duplex)
    std::vector<Airtime> heard;                         // frames on the air here (collisions)
    std::int64_t rx_buffer_bytes = 0;                   // bytes in reception now
  };

  void Try(TimeNs t, int n);
  void End(TimeNs t, std::uint32_t slot);

  Kernel& kernel_;
  ArdusimParams params_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> active_tx_;  // frames on the air
};

}  // namespace swarmsim::netsim
