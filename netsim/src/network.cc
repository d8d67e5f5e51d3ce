// Network: inputs, the event loop, positions, neighbour lists, statistics.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "network_impl.h"
#include "swarmsim/netsim/propagation.h"

namespace swarmsim::netsim {

Network::Impl::Impl(const ChannelConfig& config, int node_count, std::uint64_t seed,
                    Buildings buildings)
    : config_(config), node_count_(node_count), seed_(seed), buildings_(std::move(buildings)) {
  Validate(config_);
  if (node_count < 0) throw std::invalid_argument("node_count: must be >= 0");
  const DcfParams& d = config_.dcf;
  standard_ = d.standard;
  timing_ = TimingOf(standard_);
  mode_ = ModeOf(standard_, d.rate_bps);
  basic_mode_ = BasicModeOf(standard_);
  aifs_ns_ = AifsNs(standard_, d.aifsn);
  eifs_ns_ = EifsNs(standard_) - AifsNs(standard_, 2) + aifs_ns_;
  cw_min_ = d.cw_min >= 0 ? d.cw_min : timing_.cw_min;
  noise_mw_ = DbmToMw(NoiseDbm(timing_.bandwidth_hz, d.noise_figure_db));
  cca_mw_ = DbmToMw(d.cca_energy_dbm);
  sync_dbm_ = std::max(d.sensitivity_dbm, d.preamble_detection_dbm);
  floor_dbm_ = d.interference_floor_dbm;
  const PropagationParams& p = config_.propagation;
  margin_db_ = config_.culling.shadowing_sigmas * p.shadowing_sigma_db +
               (p.nakagami ? config_.culling.fading_margin_db : 0.0);
  node_cull_range_m_ =
      MaxRangeM(p, d.tx_power_dbm + d.tx_gain_dbi + d.rx_gain_dbi + margin_db_ - floor_dbm_);
  nodes_.resize(static_cast<std::size_t>(node_count) + config_.jammers.size());
  radio_positions_.assign(static_cast<std::size_t>(node_count), Vec3{});
  for (int n = 0; n < node_count; ++n) {
    nodes_[n].backoff_rng =
        Rng(StreamKey(seed_, static_cast<std::uint64_t>(n), RandomPurpose::kBackoff));
  }
  for (std::size_t j = 0; j < config_.jammers.size(); ++j) {
    const JammerConfig& jc = config_.jammers[j];
    nodes_[node_count + j].pos = Vec3{jc.x_m, jc.y_m, jc.z_m};
    jammer_cull_range_m_.push_back(
        MaxRangeM(p, jc.tx_power_dbm + d.rx_gain_dbi + margin_db_ - floor_dbm_));
    if (jc.start_ns < jc.stop_ns) {
      queue_.Schedule(jc.start_ns,
                      EventData{EventKind::kJammerOn, static_cast<std::int32_t>(node_count + j)});
    }
  }
  grid_.Build(radio_positions_, config_.culling.grid_cell_m);
}

std::uint32_t Network::Impl::NewFrame() {
  std::uint32_t slot;
  if (!free_frames_.empty()) {
    slot = free_frames_.back();
    free_frames_.pop_back();
    frames_[slot] = Frame{};
  } else {
    slot = static_cast<std::uint32_t>(frames_.size());
    frames_.emplace_back();
  }
  frames_[slot].uid = next_frame_uid_++;
  frames_[slot].refs = 1;
  return slot;
}

void Network::Impl::Release(std::uint32_t slot) {
  Frame& f = frames_[slot];
  if (--f.refs == 0) {
    f.payload.reset();
    f.receivers.clear();
    f.receivers.shrink_to_fit();
    free_frames_.push_back(slot);
  }
}

RxCounters& Network::Impl::Link(int sender, int receiver) {
  if (node_count_ <= kDenseLinkNodes) {
    if (dense_links_.empty()) dense_links_.resize(static_cast<std::size_t>(node_count_));
    auto& row = dense_links_[sender];
    if (row.empty()) row.assign(static_cast<std::size_t>(node_count_), nullptr);
    RxCounters*& p = row[receiver];
    if (p == nullptr) {
      p = &links_[(static_cast<std::uint64_t>(sender) << 32) |
                  static_cast<std::uint32_t>(receiver)];
    }
    return *p;
  }
  return links_[(static_cast<std::uint64_t>(sender) << 32) | static_cast<std::uint32_t>(receiver)];
}

void Network::Impl::CountLost(int sender, int receiver, std::uint64_t RxCounters::*field) {
  ++(nodes_[receiver].stats.rx.*field);
  if (sender < node_count_) ++(Link(sender, receiver).*field);
}

void Network::Impl::CountLost(RxCounters* link, int receiver, std::uint64_t RxCounters::*field) {
  ++(nodes_[receiver].stats.rx.*field);
  if (link != nullptr) ++(link->*field);
}

void Network::Impl::Deliver(TimeNs t_rx, int receiver, const Frame& f, TimeNs prop_ns,
                            double rx_dbm, double sinr_db, std::vector<Delivery>& out,
                            RxCounters* link) {
  out.push_back(Delivery{receiver, f.sender, t_rx, f.seq, f.payload, rx_dbm, sinr_db});
  const TimeNs queueing = f.head_ns - f.enqueue_ns;
  const TimeNs access = f.tx_start_ns - f.head_ns;
  if (link == nullptr) link = &Link(f.sender, receiver);
  for (RxCounters* c : {&nodes_[receiver].stats.rx, link}) {
    ++c->delivered;
    c->queueing_ns += queueing;
    c->access_ns += access;
    c->airtime_ns += f.duration_ns;
    c->propagation_ns += prop_ns;
  }
}

void Network::Impl::ApplyPositions(const std::vector<Vec3>& positions) {
  bool changed = false;
  for (int n = 0; n < node_count_; ++n) {
    if (!(nodes_[n].pos == positions[n])) {
      nodes_[n].pos = positions[n];
      changed = true;
    }
  }
  if (!changed) return;
  ++position_epoch_;
  radio_positions_ = positions;
  grid_.Build(radio_positions_, config_.culling.grid_cell_m);
}

std::size_t Network::Impl::MaxPayloadBytes() const {
  switch (config_.model) {
    case ChannelModel::kArdusim80211a:
      return 1472;  // ArduSim's maximum UDP payload
    case ChannelModel::kDcf80211:
      return static_cast<std::size_t>(
          std::max(0, 4095 - config_.dcf.mac_overhead_bytes));  // PSDU <= 4095 B
    default:
      return 65507;  // largest UDP payload
  }
}

double Network::Impl::CullRangeOf(int sender) const {
  return sender < node_count_ ? node_cull_range_m_ : jammer_cull_range_m_[sender - node_count_];
}

double Network::Impl::MeanDbm(int sender, int receiver, double distance_m, double min_dbm) const {
  const DcfParams& d = config_.dcf;
  const Vec3& a = nodes_[sender].pos;
  const Vec3& b = nodes_[receiver].pos;
  const PropagationParams& p = config_.propagation;
  const double tx_dbm = sender < node_count_ ? d.tx_power_dbm + d.tx_gain_dbi
                                             : config_.jammers[sender - node_count_].tx_power_dbm;
  double loss =
      PathLossAtDistanceDb(p, distance_m, a.z + p.antenna_height_m, b.z + p.antenna_height_m);
  const double open_dbm = tx_dbm + d.rx_gain_dbi - loss;
  if (buildings_.Empty() || open_dbm < min_dbm) return open_dbm;
  // The search may stop once the building loss pushes the power below min_dbm.
  return open_dbm - buildings_.LossDb(a, b, config_.buildings, open_dbm - min_dbm);
}

std::vector<Neighbour>& Network::Impl::NeighboursOf(int sender) {
  NodeState& s = nodes_[sender];
  if (s.cache_epoch == position_epoch_) return s.neighbours;
  s.cache_epoch = position_epoch_;
  s.neighbours.clear();
  // With culling, receivers whose mean power + margin is below the floor are
  // dropped, so their building search may stop early; without culling every
  // receiver gets its exact mean power.
  const double min_dbm = config_.culling.enabled ? floor_dbm_ - margin_db_ : -INFINITY;
  const auto add = [&](int r) {
    if (r == sender) return;
    const double dist = Distance(s.pos, nodes_[r].pos);
    const double mean = MeanDbm(sender, r, dist, min_dbm);
    const auto prop = static_cast<TimeNs>(std::llround(dist / kSpeedOfLightMps * 1e9));
    s.neighbours.push_back(Neighbour{r, mean, prop, dist, DbmToMw(mean), nullptr});
  };
  if (config_.culling.enabled) {
    std::vector<int> candidates;
    grid_.Query(s.pos, std::min(CullRangeOf(sender), 1e7), candidates);
    for (int r : candidates) add(r);
    // Receivers that cannot reach the floor even with the margin.
    std::erase_if(s.neighbours,
                  [&](const Neighbour& nb) { return nb.mean_dbm + margin_db_ < floor_dbm_; });
  } else {
    for (int r = 0; r < node_count_; ++r) add(r);
  }
  return s.neighbours;
}

void Network::Impl::Dispatch(TimeNs t, const EventData& e, std::vector<Delivery>& out) {
  switch (e.kind) {
    case EventKind::kSetPositions:
      ApplyPositions(pending_positions_.front());
      pending_positions_.pop_front();
      break;
    case EventKind::kTransmit:
      if (config_.model == ChannelModel::kDcf80211)
        DcfEnqueue(t, e.node, e.frame);
      else if (config_.model == ChannelModel::kArdusim80211a)
        ArdusimEnqueue(t, e.node, e.frame);
      else
        SimpleTransmit(t, e.node, e.frame);
      break;
    case EventKind::kRadioOn:
      if (config_.model == ChannelModel::kDcf80211)
        DcfRadioOn(t, e.node);
      else if (!nodes_[e.node].radio_on) {
        nodes_[e.node].radio_on = true;
        if (config_.model == ChannelModel::kArdusim80211a) ArdusimTry(t, e.node);
      }
      break;
    case EventKind::kRadioOff:
      if (config_.model == ChannelModel::kDcf80211) {
        DcfRadioOff(t, e.node);
      } else {
        NodeState& n = nodes_[e.node];
        n.radio_on = false;
        for (std::uint32_t slot : n.queue) {
          ++n.stats.lost_tx_radio_off;
          Release(slot);
        }
        n.queue.clear();
      }
      break;
    case EventKind::kAccess:
      DcfAccess(t, e.node);
      break;
    case EventKind::kTxEnd:
      DcfTxEnd(t, e.node, e.frame);
      break;
    case EventKind::kRxStart:
      DcfRxStart(t, e.node, e.frame, e.power_mw, e.link);
      break;
    case EventKind::kRxEnd:
      DcfRxEnd(t, e.node, e.frame, out);
      break;
    case EventKind::kJammerOn:
      DcfJammerOn(t, e.node);
      break;
    case EventKind::kSimpleDeliver:
      SimpleDeliver(t, e.frame, out);
      break;
    case EventKind::kArdusimTry:
      ArdusimTry(t, e.node);
      break;
    case EventKind::kArdusimEnd:
      ArdusimEnd(t, e.frame, out);
      break;
  }
}

void Network::Impl::Run(TimeNs t_end_ns, std::vector<Delivery>& out) {
  if (t_end_ns < queue_.Now()) {
    throw std::invalid_argument("AdvanceTo: t_end_ns " + std::to_string(t_end_ns) +
                                " is before the clock " + std::to_string(queue_.Now()));
  }
  const std::size_t first = out.size();
  while (queue_.NextTime() < t_end_ns) {
    const auto e = queue_.Pop();
    ++events_run_;
    Dispatch(e.t_ns, e.payload, out);
  }
  queue_.SetNow(t_end_ns);
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
            [](const Delivery& a, const Delivery& b) {
              if (a.t_rx_ns != b.t_rx_ns) return a.t_rx_ns < b.t_rx_ns;
              if (a.receiver != b.receiver) return a.receiver < b.receiver;
              if (a.sender != b.sender) return a.sender < b.sender;
              return a.seq < b.seq;
            });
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
  CheckTime("SetPositions", t_ns, impl_->queue_.Now());
  if (static_cast<int>(positions_enu_m.size()) != impl_->node_count_) {
    throw std::invalid_argument("SetPositions: " + std::to_string(positions_enu_m.size()) +
                                " positions for " + std::to_string(impl_->node_count_) + " nodes");
  }
  for (std::size_t i = 0; i < positions_enu_m.size(); ++i) {
    const Vec3& p = positions_enu_m[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw std::invalid_argument("SetPositions: position of node " + std::to_string(i) +
                                  " is not finite");
    }
  }
  impl_->pending_positions_.emplace_back(positions_enu_m.begin(), positions_enu_m.end());
  impl_->queue_.Schedule(t_ns, EventData{EventKind::kSetPositions});
}

std::uint64_t Network::Transmit(TimeNs t_ns, int node, std::vector<std::uint8_t> payload) {
  CheckTime("Transmit", t_ns, impl_->queue_.Now());
  CheckNode("Transmit", node, impl_->node_count_);
  const std::size_t max_bytes = impl_->MaxPayloadBytes();
  if (payload.size() > max_bytes) {
    throw std::invalid_argument("Transmit: payload of " + std::to_string(payload.size()) +
                                " B exceeds the model's maximum of " + std::to_string(max_bytes) +
                                " B");
  }
  const std::uint32_t slot = impl_->NewFrame();
  Frame& f = impl_->frames_[slot];
  f.sender = node;
  f.seq = impl_->nodes_[node].next_seq++;
  f.payload = std::make_shared<const std::vector<std::uint8_t>>(std::move(payload));
  f.enqueue_ns = t_ns;
  impl_->queue_.Schedule(t_ns, EventData{EventKind::kTransmit, node, slot});
  return f.seq;
}

void Network::SetRadioEnabled(TimeNs t_ns, int node, bool enabled) {
  CheckTime("SetRadioEnabled", t_ns, impl_->queue_.Now());
  CheckNode("SetRadioEnabled", node, impl_->node_count_);
  impl_->queue_.Schedule(t_ns,
                         EventData{enabled ? EventKind::kRadioOn : EventKind::kRadioOff, node});
}

std::vector<Delivery> Network::AdvanceTo(TimeNs t_end_ns) {
  std::vector<Delivery> out;
  impl_->Run(t_end_ns, out);
  return out;
}

void Network::AdvanceTo(TimeNs t_end_ns, std::vector<Delivery>& out) { impl_->Run(t_end_ns, out); }

Statistics Network::GetStatistics() const {
  Statistics s;
  const TimeNs now = impl_->queue_.Now();
  for (int n = 0; n < impl_->node_count_; ++n) {
    NodeStats ns = impl_->nodes_[n].stats;
    if (impl_->nodes_[n].busy) ns.busy_ns += now - impl_->nodes_[n].busy_since_ns;
    ns.observed_ns = now;
    s.nodes.push_back(ns);
  }
  for (const auto& [key, counters] : impl_->links_) {
    const RxCounters& k = counters;
    if (k.delivered + k.lost_range + k.lost_sinr + k.lost_rx_busy_tx + k.lost_radio_off == 0)
      continue;
    s.links.push_back(
        LinkStats{static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu), counters});
  }
  std::sort(s.links.begin(), s.links.end(), [](const LinkStats& a, const LinkStats& b) {
    return a.sender != b.sender ? a.sender < b.sender : a.receiver < b.receiver;
  });
  return s;
}

TimeNs Network::Now() const { return impl_->queue_.Now(); }
int Network::NodeCount() const { return impl_->node_count_; }
std::uint64_t Network::EventCount() const { return impl_->events_run_; }

double Network::CullingRangeM() const {
  switch (impl_->config_.model) {
    case ChannelModel::kIdeal:
      return INFINITY;
    case ChannelModel::kRange:
      return impl_->config_.range.range_m;
    case ChannelModel::kArdusim80211a:
      return impl_->config_.ardusim.max_range_m;
    case ChannelModel::kDcf80211:
      return impl_->node_cull_range_m_;
  }
  return INFINITY;
}

double Network::MeanRxPowerDbm(int sender, int receiver) const {
  CheckNode("MeanRxPowerDbm", sender, impl_->node_count_);
  CheckNode("MeanRxPowerDbm", receiver, impl_->node_count_);
  return impl_->MeanDbm(sender, receiver,
                        Distance(impl_->nodes_[sender].pos, impl_->nodes_[receiver].pos));
}

}  // namespace swarmsim::netsim
