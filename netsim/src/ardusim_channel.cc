#include "ardusim_channel.h"

#include <algorithm>
#include <cmath>

#include "swarmsim/core/check.h"
#include "swarmsim/core/random.h"
#include "swarmsim/netsim/phy.h"
#include "swarmsim/netsim/streams.h"

namespace swarmsim::netsim {

ArdusimChannel::ArdusimChannel(Kernel& kernel, const ArdusimParams& params)
    : kernel_(kernel), params_(params), nodes_(static_cast<std::size_t>(kernel.node_count)) {}

void ArdusimChannel::Enqueue(TimeNs t, int n, std::uint32_t slot) {
  Node& node = nodes_[n];
  NodeStats& stats = kernel_.counters.Node(n);
  if (!node.radio_on) {
    ++stats.lost_tx_radio_off;
    kernel_.frames.Release(slot);
    return;
  }
  if (static_cast<int>(node.queue.size()) >= params_.queue_packets) {
    ++stats.lost_queue_full;
    kernel_.frames.Release(slot);
    return;
  }
  ++stats.enqueued;
  node.queue.push_back(slot);
  if (node.queue.size() == 1 && !node.transmitting) {
    kernel_.frames[slot].head_ns = t;
    if (!node.access.Valid()) Try(t, n);
  }
}

void ArdusimChannel::SetRadio(TimeNs t, int n, bool on) {
  Node& node = nodes_[n];
  if (on) {
    if (node.radio_on) return;
    node.radio_on = true;
    Try(t, n);
    return;
  }
  node.radio_on = false;
  for (std::uint32_t slot : node.queue) {
    ++kernel_.counters.Node(n).lost_tx_radio_off;
    kernel_.frames.Release(slot);
  }
  node.queue.clear();
}

void ArdusimChannel::Handle(TimeNs t, const Event& e) {
  switch (e.kind) {
    case EventKind::kArdusimTry:
      Try(t, e.node);
      return;
    case EventKind::kArdusimEnd:
      End(t, e.frame);
      return;
    default:
      SWARMSIM_DEMAND_MSG(false, "not an ardusim_80211a event");
  }
}

void ArdusimChannel::Try(TimeNs t, int n) {
  Node& node = nodes_[n];
  node.access = {};
  if (node.transmitting || node.queue.empty() || !node.radio_on) return;
  const Vec3& pos = kernel_.positions[n];
  if (params_.carrier_sensing) {
    // Wait until no node in range is transmitting.
    TimeNs busy_until = t;
    for (std::uint32_t other : active_tx_) {
      const Frame& o = kernel_.frames[other];
      if (o.tx_start_ns + o.duration_ns > t &&
          (kernel_.positions[o.sender] - pos).norm() <= params_.max_range_m) {
        busy_until = std::max(busy_until, o.tx_start_ns + o.duration_ns);
      }
    }
    if (busy_until > t) {
      node.access = kernel_.queue.Schedule(busy_until, Event{EventKind::kArdusimTry, n});
      return;
    }
  }
  const std::uint32_t slot = node.queue.front();
  node.queue.pop_front();
  Frame& f = kernel_.frames[slot];
  f.tx_start_ns = t;
  f.duration_ns = ArdusimAirtimeNs(static_cast<std::int64_t>(f.payload->size()));
  node.transmitting = true;
  node.last_tx_start_ns = t;
  node.last_tx_end_ns = t + f.duration_ns;
  ++kernel_.counters.Node(n).sent;
  const auto bytes = static_cast<std::int64_t>(f.payload->size());
  for (int r = 0; r < kernel_.node_count; ++r) {
    if (r == n) continue;
    const double d = (pos - kernel_.positions[r]).norm();
    if (d > params_.max_range_m) {
      kernel_.counters.CountLost(n, r, &RxCounters::lost_range);
      continue;
    }
    Node& rx = nodes_[r];
    if (rx.heard.size() >= 16) {
      std::erase_if(rx.heard, [t](const Airtime& a) { return a.end_ns <= t; });
    }
    rx.heard.push_back(Airtime{f.uid, t, t + f.duration_ns});
    const bool overflow = rx.rx_buffer_bytes + bytes > params_.rx_buffer_bytes;
    if (!overflow) rx.rx_buffer_bytes += bytes;
    f.receivers.emplace_back(r, d);
    f.rx_overflow.push_back(overflow ? 1 : 0);
  }
  active_tx_.push_back(slot);
  kernel_.queue.Schedule(t + f.duration_ns, Event{EventKind::kArdusimEnd, n, slot});
}

void ArdusimChannel::End(TimeNs t, std::uint32_t slot) {
  const Frame& f = kernel_.frames[slot];
  const TimeNs start = f.tx_start_ns, end = t;
  const auto bytes = static_cast<std::int64_t>(f.payload->size());
  for (std::size_t i = 0; i < f.receivers.size(); ++i) {
    const auto [r, d] = f.receivers[i];
    Node& rx = nodes_[r];
    if (!f.rx_overflow[i]) rx.rx_buffer_bytes -= bytes;
    if (!rx.radio_on) {
      kernel_.counters.CountLost(f.sender, r, &RxCounters::lost_radio_off);
      continue;
    }
    // Half duplex: the receiver's own transmission overlapped this frame.
    if (rx.last_tx_start_ns < end && rx.last_tx_end_ns > start && rx.last_tx_start_ns >= 0) {
      kernel_.counters.CountLost(f.sender, r, &RxCounters::lost_rx_busy_tx);
      continue;
    }
    bool collided = f.rx_overflow[i] != 0;
    if (params_.collision_detection) {
      for (const Airtime& a : rx.heard) {
        if (a.uid != f.uid && a.start_ns < end && a.end_ns > start) collided = true;
      }
    }
    RandomStream draw(kernel_.seed, StreamComponent::kNetsim, NetsimPurpose::kArdusimLoss,
                      static_cast<std::uint64_t>(r), f.uid);
    const double loss = std::min(1.0, params_.loss_a_per_m2 * d * d + params_.loss_b_per_m * d);
    const bool lost_draw = draw.Uniform() < loss;
    if (collided || lost_draw) {
      kernel_.counters.CountLost(f.sender, r, &RxCounters::lost_sinr);
      continue;
    }
    kernel_.Deliver(t, r, f, 0, NAN, NAN);
  }
  const int n = f.sender;
  Node& sender = nodes_[n];
  sender.transmitting = false;
  std::erase(active_tx_, slot);
  kernel_.frames.Release(slot);
  if (!sender.queue.empty()) {
    kernel_.frames[sender.queue.front()].head_ns = t;
    Try(t, n);
  }
}

}  // namespace swarmsim::netsim
