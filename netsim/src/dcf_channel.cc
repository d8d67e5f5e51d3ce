#include "dcf_channel.h"

#include <algorithm>
#include <cmath>

#include "swarmsim/core/check.h"
#include "swarmsim/netsim/propagation.h"

namespace swarmsim::netsim {

namespace {

// Fewer receivers than this are evaluated on the calling thread alone: waking
// the pool would cost more than it saves. Changes no result.
constexpr std::size_t kMinParallelReceivers = 64;

}  // namespace

DcfChannel::DcfChannel(const ChannelConfig& config, Kernel& kernel, Buildings buildings)
    : config_(config),
      kernel_(kernel),
      buildings_(std::move(buildings)),
      pool_(ResolvedThreads(config.threads)),
      visits_(static_cast<std::size_t>(pool_.Size())) {
  const DcfParams& d = config_.dcf;
  const PropagationParams& p = config_.propagation;
  const PhyTiming timing = TimingOf(d.standard);
  phy_config_ = OfdmPhyConfig{d.standard,
                              timing,
                              ModeOf(d.standard, d.rate_bps),
                              BasicModeOf(d.standard),
                              d.mac_overhead_bytes,
                              DbmToMw(NoiseDbm(timing.bandwidth_hz, d.noise_figure_db)),
                              DbmToMw(d.cca_energy_dbm),
                              d.capture,
                              d.capture_threshold_db,
                              d.capture_window_ns};
  const TimeNs aifs_ns = AifsNs(d.standard, d.aifsn);
  mac_config_ =
      DcfMacConfig{timing.slot_ns, aifs_ns, EifsNs(d.standard) - AifsNs(d.standard, 2) + aifs_ns,
                   d.cw_min >= 0 ? d.cw_min : timing.cw_min, d.queue_packets};
  sync_dbm_ = std::max(d.sensitivity_dbm, d.preamble_detection_dbm);
  floor_dbm_ = d.interference_floor_dbm;
  loss_ = MakeLossChain(config_, buildings_, kernel_.seed);
  for (const PropagationLoss* m = loss_.get(); m != nullptr; m = m->next()) {
    if (m->Random() && random_loss_ == nullptr) random_loss_ = m;
    margin_db_ += m->CullingMarginDb();
  }
  node_cull_range_m_ =
      MaxRangeM(p, d.tx_power_dbm + d.tx_gain_dbi + d.rx_gain_dbi + margin_db_ - floor_dbm_);
  const int n = kernel_.node_count;
  phys_.reserve(static_cast<std::size_t>(n));
  macs_.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    phys_.emplace_back(i, phy_config_, kernel_, *this, scratch_);
    macs_.emplace_back(i, mac_config_, kernel_, phys_.back());
  }
  for (int i = 0; i < n; ++i) phys_[i].SetListener(&macs_[i]);
  neighbours_.resize(static_cast<std::size_t>(n) + config_.jammers.size());
  for (std::size_t j = 0; j < config_.jammers.size(); ++j) {
    const JammerConfig& jc = config_.jammers[j];
    jammer_positions_m_.push_back(Vec3{jc.x_m, jc.y_m, jc.z_m});
    jammer_cull_range_m_.push_back(
        MaxRangeM(p, jc.tx_power_dbm + d.rx_gain_dbi + margin_db_ - floor_dbm_));
    if (jc.start_ns < jc.stop_ns) {
      kernel_.queue.Schedule(jc.start_ns,
                             Event{EventKind::kJammerOn, static_cast<std::int32_t>(n + j)});
    }
  }
  IndexPositions();
}

void DcfChannel::Enqueue(TimeNs t, int node, std::uint32_t frame) { macs_[node].Enqueue(t, frame); }

void DcfChannel::SetRadio(TimeNs t, int node, bool on) {
  if (on)
    phys_[node].TurnOn(t);
  else
    phys_[node].TurnOff(t);
}

void DcfChannel::Handle(TimeNs t, const Event& e) {
  switch (e.kind) {
    case EventKind::kAccess:
      macs_[e.node].Access(t);
      return;
    case EventKind::kTxEnd:
      phys_[e.node].TxEnd(t, e.frame);
      return;
    case EventKind::kRxStart:
      phys_[e.node].RxStart(t, e.frame, e.power_mw, e.link);
      return;
    case EventKind::kRxEnd:
      phys_[e.node].RxEnd(t, e.frame);
      return;
    case EventKind::kJammerOn:
      JammerOn(t, e.node);
      return;
    default:
      SWARMSIM_DEMAND_MSG(false, "not a dcf_80211 event");
  }
}

void DcfChannel::PositionsChanged() { IndexPositions(); }

void DcfChannel::IndexPositions() {
  points_.clear();
  for (const Vec3& p : kernel_.positions) points_.push_back(Box2::Point(p.head<2>()));
  grid_.Build(points_, config_.culling.grid_cell_m);
}

std::size_t DcfChannel::MaxPayloadBytes() const {
  return static_cast<std::size_t>(std::max(0, 4095 - config_.dcf.mac_overhead_bytes));
}

TimeNs DcfChannel::OpenBusyNs(int node, TimeNs now_ns) const {
  return phys_[node].OpenBusyNs(now_ns);
}

const Vec3& DcfChannel::PositionOf(int node) const {
  return node < kernel_.node_count ? kernel_.positions[node]
                                   : jammer_positions_m_[node - kernel_.node_count];
}

double DcfChannel::TxPowerDbm(int sender) const {
  return sender < kernel_.node_count ? config_.dcf.tx_power_dbm + config_.dcf.tx_gain_dbi
                                     : config_.jammers[sender - kernel_.node_count].tx_power_dbm;
}

double DcfChannel::CullRangeOf(int sender) const {
  return sender < kernel_.node_count ? node_cull_range_m_
                                     : jammer_cull_range_m_[sender - kernel_.node_count];
}

double DcfChannel::MeanDbm(int sender, int receiver, double distance_m, double cutoff_dbm,
                           Buildings::Visits* visits) const {
  LinkSample link;
  link.tx = sender;
  link.rx = receiver;
  link.tx_position_m = &PositionOf(sender);
  link.rx_position_m = &PositionOf(receiver);
  link.distance_m = distance_m;
  link.cutoff_dbm = cutoff_dbm;
  link.visits = visits;
  return loss_->RxPowerDbm(TxPowerDbm(sender) + config_.dcf.rx_gain_dbi, link, random_loss_);
}

double DcfChannel::MeanRxPowerDbm(int sender, int receiver) const {
  return MeanDbm(sender, receiver, (PositionOf(sender) - PositionOf(receiver)).norm(), -INFINITY);
}

DcfChannel::Neighbours& DcfChannel::NeighboursOf(int sender) {
  Neighbours& cache = neighbours_[sender];
  if (cache.epoch == kernel_.position_epoch) return cache;
  cache.epoch = kernel_.position_epoch;
  std::vector<Neighbour>& list = cache.list;
  list.clear();
  // With culling, receivers whose mean power + margin is below the floor are
  // dropped, so their building search may stop early; without culling every
  // receiver gets its exact mean power.
  const double cutoff_dbm = config_.culling.enabled ? floor_dbm_ - margin_db_ : -INFINITY;
  const Vec3& s = PositionOf(sender);
  candidates_.clear();
  if (config_.culling.enabled) {
    // The radios within the culling range, in increasing index.
    const double range_m = std::min(CullRangeOf(sender), 1e7);
    grid_.ForEachInCells(Box2::Around(s.head<2>(), range_m), [&](std::uint32_t r) {
      if (static_cast<int>(r) != sender &&
          (kernel_.positions[r] - s).squaredNorm() <= range_m * range_m)
        candidates_.push_back(static_cast<int>(r));
    });
    std::sort(candidates_.begin(), candidates_.end());
  } else {
    for (int r = 0; r < kernel_.node_count; ++r) {
      if (r != sender) candidates_.push_back(r);
    }
  }
  list.resize(candidates_.size());
  pool_.Run(candidates_.size(), kMinParallelReceivers,
            [&](int slice, std::size_t begin, std::size_t end) {
              for (std::size_t i = begin; i < end; ++i) {
                const int r = candidates_[i];
                const double dist = (s - kernel_.positions[r]).norm();
                const double mean = MeanDbm(sender, r, dist, cutoff_dbm, &visits_[slice]);
                const TimeNs prop = SecondsToNs(dist / kSpeedOfLightMps);
                list[i] = Neighbour{r, mean, prop, dist, DbmToMw(mean), nullptr};
              }
            });
  // Receivers that cannot reach the floor even with the margin.
  if (config_.culling.enabled)
    std::erase_if(list, [&](const Neighbour& nb) { return nb.mean_dbm + margin_db_ < floor_dbm_; });
  // The receivers that may reach the sync threshold (those a frame may give
  // events), by arrival.
  cache.by_arrival.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].mean_dbm + margin_db_ >= sync_dbm_)
      cache.by_arrival.push_back(static_cast<std::uint32_t>(i));
  }
  std::stable_sort(
      cache.by_arrival.begin(), cache.by_arrival.end(),
      [&](std::uint32_t a, std::uint32_t b) { return list[a].prop_ns < list[b].prop_ns; });
  return cache;
}

void DcfChannel::DrawRxDbm(TimeNs t, const Frame& f, int sender,
                           const std::vector<Neighbour>& list) {
  rx_dbm_.resize(list.size());
  pool_.Run(list.size(), kMinParallelReceivers, [&](int, std::size_t begin, std::size_t end) {
    LinkSample link;
    link.tx = sender;
    link.tx_position_m = &PositionOf(sender);
    link.t_ns = t;
    link.frame_uid = f.uid;
    for (std::size_t i = begin; i < end; ++i) {
      const Neighbour& nb = list[i];
      link.rx = nb.node;
      link.rx_position_m = &kernel_.positions[nb.node];
      link.distance_m = nb.distance_m;
      rx_dbm_[i] = random_loss_->RxPowerDbm(nb.mean_dbm, link);
    }
  });
}

void DcfChannel::Radiate(TimeNs t, std::uint32_t slot) {
  Frame& f = kernel_.frames[slot];
  const int s = f.sender;
  Neighbours& neighbours = NeighboursOf(s);
  std::vector<Neighbour>& list = neighbours.list;
  if (random_loss_ != nullptr) DrawRxDbm(t, f, s, list);
  // In receiver order: the signals >= the floor, the counters, and which
  // receivers (>= the sync threshold) get a kRxStart and a kRxEnd event.
  constexpr std::uint32_t kNoEvents = 0xffffffffu;
  rx_mw_.resize(list.size());
  sync_rank_.resize(list.size());
  std::uint32_t synced = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Neighbour& nb = list[i];
    sync_rank_[i] = kNoEvents;
    const double dbm = random_loss_ != nullptr ? rx_dbm_[i] : nb.mean_dbm;
    if (dbm < floor_dbm_) continue;
    const double mw = random_loss_ != nullptr ? DbmToMw(dbm) : nb.mean_mw;
    rx_mw_[i] = mw;
    const TimeNs start = t + nb.prop_ns;
    phys_[nb.node].AddSignal(t, Signal{f.uid, start, start + f.duration_ns, mw});
    if (dbm >= sync_dbm_) {
      kernel_.frames.AddRef(slot, 2);
      if (nb.link == nullptr && !f.jammer) {
        nb.link = &kernel_.counters.Link(s, nb.node);
      } else if (nb.link != nullptr) {
        __builtin_prefetch(nb.link, 1);  // the reception's end counts on it
      }
      sync_rank_[i] = synced++;
    } else if (!f.jammer) {
      ++kernel_.counters.Node(nb.node).rx.lost_range;  // heard as interference only
    }
  }
  if (synced == 0) return;
  // The k-th such receiver's events have uids first + 2k and first + 2k + 1, as
  // if scheduled one by one in receiver order. By arrival (ties in receiver
  // order, hence in uid order) the starts are sorted, and so are the ends
  // (start + duration); merged, they are the batch.
  const std::uint64_t first = kernel_.queue.TakeUids(2 * static_cast<std::uint64_t>(synced));
  const auto start_of = [&](std::uint32_t i) {
    const Neighbour& nb = list[i];
    return QueuedEvent{
        t + nb.prop_ns, first + 2 * static_cast<std::uint64_t>(sync_rank_[i]),
        Event{EventKind::kRxStart, nb.node, slot, rx_mw_[i], f.jammer ? nullptr : nb.link}};
  };
  starts_.clear();
  for (const std::uint32_t i : neighbours.by_arrival) {
    if (sync_rank_[i] != kNoEvents) starts_.push_back(start_of(i));
  }
  if (starts_.size() != synced) {  // a draw above the margin: sort this frame's own
    starts_.clear();
    for (std::uint32_t i = 0; i < list.size(); ++i) {
      if (sync_rank_[i] != kNoEvents) starts_.push_back(start_of(i));
    }
    std::stable_sort(starts_.begin(), starts_.end(),
                     [](const QueuedEvent& x, const QueuedEvent& y) { return x.t_ns < y.t_ns; });
  }
  const auto end_of = [&](const QueuedEvent& start) {
    QueuedEvent end = start;
    end.t_ns += f.duration_ns;
    end.uid += 1;
    end.payload.kind = EventKind::kRxEnd;
    return end;
  };
  arrivals_.clear();
  std::size_t a = 0, b = 0;
  while (b < starts_.size()) {
    const QueuedEvent end = end_of(starts_[b]);
    if (a < starts_.size() &&
        (starts_[a].t_ns < end.t_ns || (starts_[a].t_ns == end.t_ns && starts_[a].uid < end.uid))) {
      arrivals_.push_back(starts_[a++]);
    } else {
      arrivals_.push_back(end);
      ++b;
    }
  }
  kernel_.queue.ScheduleSorted(arrivals_);
}

void DcfChannel::JammerOn(TimeNs t, int jammer) {
  const JammerConfig& jc = config_.jammers[jammer - kernel_.node_count];
  const std::uint32_t slot = kernel_.frames.New();
  Frame& f = kernel_.frames[slot];
  f.sender = jammer;
  f.jammer = true;
  f.enqueue_ns = f.head_ns = f.tx_start_ns = t;
  f.duration_ns = std::max<TimeNs>(
      1, static_cast<TimeNs>(std::llround(jc.duty_cycle * static_cast<double>(jc.period_ns))));
  Radiate(t, slot);
  kernel_.frames.Release(slot);
  if (t + jc.period_ns < jc.stop_ns)
    kernel_.queue.Schedule(t + jc.period_ns, Event{EventKind::kJammerOn, jammer});
}

}  // namespace swarmsim::netsim
