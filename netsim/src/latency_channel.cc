#include "latency_channel.h"

#include <cmath>

#include "swarmsim/core/check.h"

namespace swarmsim::netsim {

LatencyChannel::LatencyChannel(Kernel& kernel, TimeNs latency_ns, double range_m)
    : kernel_(kernel),
      latency_ns_(latency_ns),
      range_m_(range_m),
      radio_on_(static_cast<std::size_t>(kernel.node_count), 1) {}

void LatencyChannel::Enqueue(TimeNs t, int n, std::uint32_t slot) {
  NodeStats& stats = kernel_.counters.Node(n);
  if (!radio_on_[n]) {
    ++stats.lost_tx_radio_off;
    kernel_.frames.Release(slot);
    return;
  }
  ++stats.enqueued;
  ++stats.sent;
  Frame& f = kernel_.frames[slot];
  f.head_ns = f.tx_start_ns = t;
  f.duration_ns = 0;
  const Vec3& p = kernel_.positions[n];
  for (int r = 0; r < kernel_.node_count; ++r) {
    if (r == n) continue;
    const double d = (p - kernel_.positions[r]).norm();
    if (d > range_m_) {
      kernel_.counters.CountLost(n, r, &RxCounters::lost_range);
      continue;
    }
    f.receivers.emplace_back(r, d);
  }
  kernel_.queue.Schedule(t + latency_ns_, Event{EventKind::kLatencyDeliver, n, slot});
}

void LatencyChannel::SetRadio(TimeNs, int n, bool on) { radio_on_[n] = on; }

void LatencyChannel::Handle(TimeNs t, const Event& e) {
  SWARMSIM_DEMAND(e.kind == EventKind::kLatencyDeliver);
  const Frame& f = kernel_.frames[e.frame];
  for (const auto& [r, d] : f.receivers) {
    if (!radio_on_[r]) {
      kernel_.counters.CountLost(f.sender, r, &RxCounters::lost_radio_off);
      continue;
    }
    kernel_.Deliver(t, r, f, t - f.tx_start_ns, NAN, NAN);
  }
  kernel_.frames.Release(e.frame);
}

}  // namespace swarmsim::netsim
