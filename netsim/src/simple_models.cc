// The ideal, range and ardusim_80211a channel models.
#include <algorithm>
#include <cmath>

#include "network_impl.h"

namespace swarmsim::netsim {

// ---- ideal and range: no medium, a fixed latency ----

void Network::Impl::SimpleTransmit(TimeNs t, int n, std::uint32_t slot) {
  NodeState& node = nodes_[n];
  Frame& f = frames_[slot];
  if (!node.radio_on) {
    ++node.stats.lost_tx_radio_off;
    Release(slot);
    return;
  }
  ++node.stats.enqueued;
  ++node.stats.sent;
  const bool is_range = config_.model == ChannelModel::kRange;
  const TimeNs latency = is_range ? config_.range.latency_ns : config_.ideal.latency_ns;
  f.head_ns = f.tx_start_ns = t;
  f.duration_ns = 0;
  for (int r = 0; r < node_count_; ++r) {
    if (r == n) continue;
    const double d = Distance(node.pos, nodes_[r].pos);
    if (is_range && d > config_.range.range_m) {
      CountLost(n, r, &RxCounters::lost_range);
      continue;
    }
    f.receivers.emplace_back(r, d);
  }
  queue_.Schedule(t + latency, EventData{EventKind::kSimpleDeliver, n, slot});
}

void Network::Impl::SimpleDeliver(TimeNs t, std::uint32_t slot, std::vector<Delivery>& out) {
  const Frame& f = frames_[slot];
  for (const auto& [r, d] : f.receivers) {
    if (!nodes_[r].radio_on) {
      CountLost(f.sender, r, &RxCounters::lost_radio_off);
      continue;
    }
    Deliver(t, r, f, t - f.tx_start_ns, NAN, NAN, out);
  }
  Release(slot);
}

// ---- ardusim_80211a ----

void Network::Impl::ArdusimEnqueue(TimeNs t, int n, std::uint32_t slot) {
  NodeState& node = nodes_[n];
  if (!node.radio_on) {
    ++node.stats.lost_tx_radio_off;
    Release(slot);
    return;
  }
  if (static_cast<int>(node.queue.size()) >= config_.ardusim.queue_packets) {
    ++node.stats.lost_queue_full;
    Release(slot);
    return;
  }
  ++node.stats.enqueued;
  node.queue.push_back(slot);
  if (node.queue.size() == 1 && !node.transmitting) {
    frames_[slot].head_ns = t;
    if (!node.access.Valid()) ArdusimTry(t, n);
  }
}

void Network::Impl::ArdusimTry(TimeNs t, int n) {
  NodeState& node = nodes_[n];
  node.access = {};
  if (node.transmitting || node.queue.empty() || !node.radio_on) return;
  const ArdusimParams& a = config_.ardusim;
  if (a.carrier_sensing) {
    // Wait until no node in range is transmitting (exact, where ArduSim
    // polls every 1 ms).
    TimeNs busy_until = t;
    for (std::uint32_t other : active_tx_) {
      const Frame& o = frames_[other];
      if (o.tx_start_ns + o.duration_ns > t &&
          Distance(nodes_[o.sender].pos, node.pos) <= a.max_range_m) {
        busy_until = std::max(busy_until, o.tx_start_ns + o.duration_ns);
      }
    }
    if (busy_until > t) {
      node.access = queue_.Schedule(busy_until, EventData{EventKind::kArdusimTry, n});
      return;
    }
  }
  const std::uint32_t slot = node.queue.front();
  node.queue.pop_front();
  Frame& f = frames_[slot];
  f.tx_start_ns = t;
  f.duration_ns = ArdusimAirtimeNs(static_cast<std::int64_t>(f.payload->size()));
  node.transmitting = true;
  node.last_tx_start_ns = t;
  node.last_tx_end_ns = t + f.duration_ns;
  ++node.stats.sent;
  const auto bytes = static_cast<std::int64_t>(f.payload->size());
  for (int r = 0; r < node_count_; ++r) {
    if (r == n) continue;
    const double d = Distance(node.pos, nodes_[r].pos);
    if (d > a.max_range_m) {
      CountLost(n, r, &RxCounters::lost_range);
      continue;
    }
    NodeState& rx = nodes_[r];
    if (rx.signals.size() >= 16) {
      std::erase_if(rx.signals, [t](const Signal& s) { return s.end_ns <= t; });
    }
    rx.signals.push_back(Signal{f.uid, t, t + f.duration_ns, 0.0});
    const bool overflow = rx.rx_buffer_bytes + bytes > a.rx_buffer_bytes;
    if (!overflow) rx.rx_buffer_bytes += bytes;
    f.receivers.emplace_back(r, d);
    f.rx_overflow.push_back(overflow ? 1 : 0);
  }
  active_tx_.push_back(slot);
  queue_.Schedule(t + f.duration_ns, EventData{EventKind::kArdusimEnd, n, slot});
}

void Network::Impl::ArdusimEnd(TimeNs t, std::uint32_t slot, std::vector<Delivery>& out) {
  const Frame& f = frames_[slot];
  const ArdusimParams& a = config_.ardusim;
  const TimeNs start = f.tx_start_ns, end = t;
  const auto bytes = static_cast<std::int64_t>(f.payload->size());
  for (std::size_t i = 0; i < f.receivers.size(); ++i) {
    const auto [r, d] = f.receivers[i];
    NodeState& rx = nodes_[r];
    if (!f.rx_overflow[i]) rx.rx_buffer_bytes -= bytes;
    if (!rx.radio_on) {
      CountLost(f.sender, r, &RxCounters::lost_radio_off);
      continue;
    }
    // Half duplex: the receiver's own transmission overlapped this frame.
    if (rx.last_tx_start_ns < end && rx.last_tx_end_ns > start && rx.last_tx_start_ns >= 0) {
      CountLost(f.sender, r, &RxCounters::lost_rx_busy_tx);
      continue;
    }
    bool collided = f.rx_overflow[i] != 0;
    if (a.collision_detection) {
      for (const Signal& s : rx.signals) {
        if (s.uid != f.uid && s.start_ns < end && s.end_ns > start) collided = true;
      }
    }
    Rng rng(StreamKey(seed_, f.uid, RandomPurpose::kArdusimLoss, static_cast<std::uint64_t>(r)));
    const double loss = std::min(1.0, a.loss_a_per_m2 * d * d + a.loss_b_per_m * d);
    const bool lost_draw = rng.Uniform01() < loss;
    if (collided || lost_draw) {
      CountLost(f.sender, r, &RxCounters::lost_sinr);
      continue;
    }
    Deliver(t, r, f, 0, NAN, NAN, out);
  }
  NodeState& sender = nodes_[f.sender];
  sender.transmitting = false;
  std::erase(active_tx_, slot);
  const int n = f.sender;
  Release(slot);
  if (!sender.queue.empty()) {
    frames_[sender.queue.front()].head_ns = t;
    ArdusimTry(t, n);
  }
}

}  // namespace swarmsim::netsim
