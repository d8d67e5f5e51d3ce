// Network: input validation, the event loop, positions, statistics. The channel
// itself is the Channel model (channel.h) the loop hands its events to.
#include "swarmsim/netsim/network.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <string>

#include "channel.h"
#include "kernel.h"

namespace swarmsim::netsim {

struct Network::Impl {
  Impl(const ChannelConfig& config, int node_count, std::uint64_t seed, Buildings buildings);
  void Run(TimeNs t_end_ns, std::vector<Delivery>& out);
  void Dispatch(TimeNs t, const Event& e);
  void ApplyPositions(const std::vector<Vec3>& positions);

  ChannelConfig config;
  Kernel kernel;
  std::unique_ptr<Channel> channel;
  std::deque<std::vector<Vec3>> pending_positions;  // SetPositions not yet applied, oldest first
  std::vector<std::uint64_t> next_seq;              // per node
  std::uint64_t events_run = 0;
};

namespace {

const ChannelConfig& Validated(const ChannelConfig& config, int node_count) {
  Validate(config);
  if (node_count < 0) throw std::invalid_argument("node_count: must be >= 0");
  return config;
}

}  // namespace

Network::Impl::Impl(const ChannelConfig& config_in, int node_count, std::uint64_t seed,
                    Buildings buildings)
    : config(Validated(config_in, node_count)),
      kernel(node_count, seed),
      channel(MakeChannel(config, kernel, std::move(buildings))),
      next_seq(static_cast<std::size_t>(node_count), 0) {}

void Network::Impl::ApplyPositions(const std::vector<Vec3>& positions) {
  bool changed = false;
  for (int n = 0; n < kernel.node_count; ++n) {
    if (!(kernel.positions[n] == positions[n])) {
      kernel.positions[n] = positions[n];
      changed = true;
    }
  }
  if (!changed) return;
  ++kernel.position_epoch;
  channel->PositionsChanged();
}

void Network::Impl::Dispatch(TimeNs t, const Event& e) {
  switch (e.kind) {
    case EventKind::kSetPositions:
      ApplyPositions(pending_positions.front());
      pending_positions.pop_front();
      return;
    case EventKind::kTransmit:
      channel->Enqueue(t, e.node, e.frame);
      return;
    case EventKind::kRadioOn:
    case EventKind::kRadioOff:
      channel->SetRadio(t, e.node, e.kind == EventKind::kRadioOn);
      return;
    default:
      channel->Handle(t, e);
  }
}

void Network::Impl::Run(TimeNs t_end_ns, std::vector<Delivery>& out) {
  if (t_end_ns < kernel.queue.Now()) {
    throw std::invalid_argument("AdvanceTo: t_end_ns " + std::to_string(t_end_ns) +
                                " is before the clock " + std::to_string(kernel.queue.Now()));
  }
  const std::size_t first = out.size();
  kernel.out = &out;
  while (kernel.queue.NextTime() < t_end_ns) {
    const auto e = kernel.queue.Pop();
    ++events_run;
    Dispatch(e.t_ns, e.payload);
  }
  kernel.out = nullptr;
  kernel.queue.SetNow(t_end_ns);
  // Deliveries come in event order, mostly sorted already; the keys are unique
  // (a frame reaches a receiver once), so the sorted order is the only one.
  const auto before = [](const Delivery& a, const Delivery& b) {
    if (a.t_rx_ns != b.t_rx_ns) return a.t_rx_ns < b.t_rx_ns;
    if (a.receiver != b.receiver) return a.receiver < b.receiver;
    if (a.sender != b.sender) return a.sender < b.sender;
    return a.seq < b.seq;
  };
  const auto begin = out.begin() + static_cast<std::ptrdiff_t>(first);
  if (!std::is_sorted(begin, out.end(), before)) std::sort(begin, out.end(), before);
}

// ---- Network (public) ----

Network::Network(const ChannelConfig& config, int node_count, std::uint64_t seed,
                 Buildings buildings)
    : impl_(std::make_unique<Impl>(config, node_count, seed, std::move(buildings))) {}

Network::~Network() = default;

static void CheckTime(const char* what, TimeNs t_ns, TimeNs now) {
  if (t_ns < now) {
    throw std::invalid_argument(std::string(what) + ": t_ns " + std::to_string(t_ns) +
                                " is before the clock " + std::to_string(now));
  }
}

static void CheckNode(const char* what, int node, int count) {
  if (node < 0 || node >= count) {
    throw std::invalid_argument(std::string(what) + ": node " + std::to_string(node) +
                                " is not in [0, " + std::to_string(count) + ")");
  }
}

void Network::SetPositions(TimeNs t_ns, std::span<const Vec3> positions_enu_m) {
  Kernel& k = impl_->kernel;
  CheckTime("SetPositions", t_ns, k.queue.Now());
  if (static_cast<int>(positions_enu_m.size()) != k.node_count) {
    throw std::invalid_argument("SetPositions: " + std::to_string(positions_enu_m.size()) +
                                " positions for " + std::to_string(k.node_count) + " nodes");
  }
  for (std::size_t i = 0; i < positions_enu_m.size(); ++i) {
    const Vec3& p = positions_enu_m[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
      throw std::invalid_argument("SetPositions: position of node " + std::to_string(i) +
                                  " is not finite");
    }
  }
  impl_->pending_positions.emplace_back(positions_enu_m.begin(), positions_enu_m.end());
  k.queue.Schedule(t_ns, Event{EventKind::kSetPositions});
}

std::uint64_t Network::Transmit(TimeNs t_ns, int node, std::vector<std::uint8_t> payload) {
  Kernel& k = impl_->kernel;
  CheckTime("Transmit", t_ns, k.queue.Now());
  CheckNode("Transmit", node, k.node_count);
  const std::size_t max_bytes = impl_->channel->MaxPayloadBytes();
  if (payload.size() > max_bytes) {
    throw std::invalid_argument("Transmit: payload of " + std::to_string(payload.size()) +
                                " B exceeds the model's maximum of " + std::to_string(max_bytes) +
                                " B");
  }
  const std::uint32_t slot = k.frames.New();
  Frame& f = k.frames[slot];
  f.sender = node;
  f.seq = impl_->next_seq[node]++;
  f.payload = std::make_shared<const std::vector<std::uint8_t>>(std::move(payload));
  f.enqueue_ns = t_ns;
  k.queue.Schedule(t_ns, Event{EventKind::kTransmit, node, slot});
  return f.seq;
}

void Network::SetRadioEnabled(TimeNs t_ns, int node, bool enabled) {
  Kernel& k = impl_->kernel;
  CheckTime("SetRadioEnabled", t_ns, k.queue.Now());
  CheckNode("SetRadioEnabled", node, k.node_count);
  k.queue.Schedule(t_ns, Event{enabled ? EventKind::kRadioOn : EventKind::kRadioOff, node});
}

std::vector<Delivery> Network::AdvanceTo(TimeNs t_end_ns) {
  std::vector<Delivery> out;
  impl_->Run(t_end_ns, out);
  return out;
}

void Network::AdvanceTo(TimeNs t_end_ns, std::vector<Delivery>& out) { impl_->Run(t_end_ns, out); }

Statistics Network::GetStatistics() const {
  const Kernel& k = impl_->kernel;
  Statistics s;
  const TimeNs now = k.queue.Now();
  for (int n = 0; n < k.node_count; ++n) {
    NodeStats ns = k.counters.Node(n);
    ns.busy_ns += impl_->channel->OpenBusyNs(n, now);
    ns.observed_ns = now;
    s.nodes.push_back(ns);
  }
  s.links = k.counters.Links();
  return s;
}

TimeNs Network::Now() const { return impl_->kernel.queue.Now(); }
int Network::NodeCount() const { return impl_->kernel.node_count; }
std::uint64_t Network::EventCount() const { return impl_->events_run; }
double Network::CullingRangeM() const { return impl_->channel->CullingRangeM(); }

double Network::MeanRxPowerDbm(int sender, int receiver) const {
  CheckNode("MeanRxPowerDbm", sender, impl_->kernel.node_count);
  CheckNode("MeanRxPowerDbm", receiver, impl_->kernel.node_count);
  return impl_->channel->MeanRxPowerDbm(sender, receiver);
}

}  // namespace swarmsim::netsim
