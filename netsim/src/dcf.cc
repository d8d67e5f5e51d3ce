// dcf_80211: the 802.11 DCF broadcast MAC and the OFDM PHY receiver.
#include <algorithm>
#include <cmath>

#include "network_impl.h"
#include "swarmsim/netsim/error_model.h"
#include "swarmsim/netsim/propagation.h"

namespace swarmsim::netsim {

int Network::Impl::DrawBackoff(int n) {
  return static_cast<int>(
      nodes_[n].backoff_rng.UniformInt(static_cast<std::uint64_t>(cw_min_) + 1));
}

// ---- MAC ----

void Network::Impl::DcfEnqueue(TimeNs t, int n, std::uint32_t slot) {
  NodeState& node = nodes_[n];
  if (!node.radio_on) {
    ++node.stats.lost_tx_radio_off;
    Release(slot);
    return;
  }
  if (static_cast<int>(node.queue.size()) >= config_.dcf.queue_packets) {
    ++node.stats.lost_queue_full;
    Release(slot);
    return;
  }
  ++node.stats.enqueued;
  const bool was_empty = node.queue.empty();
  node.queue.push_back(slot);
  if (was_empty && !node.transmitting) {
    frames_[slot].head_ns = t;
    if (node.backoff < 0) DcfStartAccess(t, n);
  }
}

void Network::Impl::DcfStartAccess(TimeNs t, int n) {
  NodeState& node = nodes_[n];
  if (node.busy) {
    node.backoff = DrawBackoff(n);
    node.draw_on_busy = false;
  } else {
    // Idle medium: go when it has been idle for the IFS; if it turns busy
    // first, a backoff is drawn (DcfOnBusy).
    node.backoff = 0;
    node.draw_on_busy = true;
    DcfScheduleAccess(t, n);
  }
}

void Network::Impl::DcfScheduleAccess(TimeNs t, int n) {
  NodeState& node = nodes_[n];
  const TimeNs at = std::max(t, node.idle_since_ns + node.ifs_ns + node.backoff * timing_.slot_ns);
  node.access = queue_.Schedule(at, EventData{EventKind::kAccess, n});
}

void Network::Impl::DcfOnBusy(TimeNs t, int n) {
  NodeState& node = nodes_[n];
  if (!node.access.Valid()) return;
  queue_.Cancel(node.access);
  node.access = {};
  const TimeNs counting_from = node.idle_since_ns + node.ifs_ns;
  if (t > counting_from) {
    const auto slots = static_cast<int>((t - counting_from) / timing_.slot_ns);
    node.backoff -= std::min(slots, node.backoff);
  } else if (node.draw_on_busy) {
    node.backoff = DrawBackoff(n);
  }
  node.draw_on_busy = false;
}

void Network::Impl::DcfOnIdle(TimeNs t, int n) {
  NodeState& node = nodes_[n];
  node.idle_since_ns = t;
  node.ifs_ns = node.use_eifs ? eifs_ns_ : aifs_ns_;
  node.use_eifs = false;
  if (node.radio_on && node.backoff >= 0 && !node.transmitting && !node.access.Valid()) {
    DcfScheduleAccess(t, n);
  }
}

void Network::Impl::DcfAccess(TimeNs t, int n) {
  NodeState& node = nodes_[n];
  node.access = {};
  node.backoff = -1;
  node.draw_on_busy = false;
  if (!node.radio_on || node.queue.empty()) return;  // post-transmission backoff done
  const std::uint32_t slot = node.queue.front();
  node.queue.pop_front();
  DcfStartTx(t, n, slot);
}

void Network::Impl::DcfStartTx(TimeNs t, int n, std::uint32_t slot) {
  NodeState& node = nodes_[n];
  Frame& f = frames_[slot];
  f.tx_start_ns = t;
  f.duration_ns = FrameDurationNs(
      standard_, mode_,
      static_cast<std::int64_t>(f.payload->size()) + config_.dcf.mac_overhead_bytes);
  node.transmitting = true;
  node.tx_frame = slot;
  ++node.stats.sent;
  if (node.synced_uid != 0) {  // half duplex: abandon the reception
    CountLost(node.synced_link, n, &RxCounters::lost_rx_busy_tx);
    node.synced_uid = 0;
  }
  UpdateCca(t, n);
  DcfRadiate(t, slot);
  ++f.refs;
  queue_.Schedule(t + f.duration_ns, EventData{EventKind::kTxEnd, n, slot});
}

void Network::Impl::DcfTxEnd(TimeNs t, int n, std::uint32_t slot) {
  NodeState& node = nodes_[n];
  node.transmitting = false;
  Release(slot);  // the sender's reference (from the queue)
  Release(slot);  // the kTxEnd reference
  if (!node.queue.empty()) frames_[node.queue.front()].head_ns = t;
  if (node.radio_on) {
    node.backoff = DrawBackoff(n);  // post-transmission backoff, CW = CWmin
    node.draw_on_busy = false;
  }
  UpdateCca(t, n);
  if (!node.busy && node.radio_on && !node.access.Valid()) {
    // UpdateCca only calls DcfOnIdle on a change; our own transmission ending
    // into an idle medium is such a change, so this is only a safety net.
    DcfScheduleAccess(t, n);
  }
}

void Network::Impl::DcfRadioOff(TimeNs t, int n) {
  NodeState& node = nodes_[n];
  if (!node.radio_on) return;
  node.radio_on = false;
  for (std::uint32_t slot : node.queue) {
    ++node.stats.lost_tx_radio_off;
    Release(slot);
  }
  node.queue.clear();
  if (node.access.Valid()) queue_.Cancel(node.access);
  node.access = {};
  node.backoff = -1;
  node.draw_on_busy = false;
  if (node.synced_uid != 0) {
    CountLost(node.synced_link, n, &RxCounters::lost_radio_off);
    node.synced_uid = 0;
    UpdateCca(t, n);
  }
}

void Network::Impl::DcfRadioOn(TimeNs t, int n) {
  NodeState& node = nodes_[n];
  if (node.radio_on) return;
  node.radio_on = true;
  if (!node.busy) {
    node.idle_since_ns = t;  // must sense the medium for an IFS first
    node.ifs_ns = aifs_ns_;
  }
}

// ---- PHY ----

void Network::Impl::DcfRadiate(TimeNs t, std::uint32_t slot) {
  Frame& f = frames_[slot];
  const int s = f.sender;
  const PropagationParams& p = config_.propagation;
  const bool random_channel = p.shadowing_sigma_db > 0 || p.nakagami;
  for (Neighbour& nb : NeighboursOf(s)) {
    double dbm = nb.mean_dbm;
    if (p.shadowing_sigma_db > 0) {
      const auto lo = static_cast<std::uint64_t>(std::min(s, nb.node));
      const auto hi = static_cast<std::uint64_t>(std::max(s, nb.node));
      const auto block = static_cast<std::uint64_t>(t / p.shadowing_coherence_ns);
      Rng rng(StreamKey(seed_, (lo << 32) | hi, RandomPurpose::kShadowing, block));
      dbm += p.shadowing_sigma_db * rng.Normal();
    }
    if (p.nakagami) {
      const double m = nb.distance_m < p.nakagami_d1_m   ? p.nakagami_m0
                       : nb.distance_m < p.nakagami_d2_m ? p.nakagami_m1
                                                         : p.nakagami_m2;
      Rng rng(StreamKey(seed_, f.uid, RandomPurpose::kFading, static_cast<std::uint64_t>(nb.node)));
      dbm += 10.0 * std::log10(rng.Gamma(m) / m);
    }
    if (dbm < floor_dbm_) continue;
    const double mw = random_channel ? DbmToMw(dbm) : nb.mean_mw;
    const TimeNs start = t + nb.prop_ns;
    NodeState& r = nodes_[nb.node];
    if (r.signals.size() >= 16) PruneSignals(t, r);
    r.signals.push_back(Signal{f.uid, start, start + f.duration_ns, mw});
    if (dbm >= sync_dbm_) {
      f.refs += 2;
      if (nb.link == nullptr && !f.jammer) nb.link = &Link(s, nb.node);
      RxCounters* link = f.jammer ? nullptr : nb.link;
      queue_.Schedule(start, EventData{EventKind::kRxStart, nb.node, slot, mw, link});
      queue_.Schedule(start + f.duration_ns, EventData{EventKind::kRxEnd, nb.node, slot, mw, link});
    } else if (!f.jammer) {
      ++r.stats.rx.lost_range;  // heard as interference only
    }
  }
}

void Network::Impl::PruneSignals(TimeNs t, NodeState& node) {
  const TimeNs cutoff = node.synced_uid != 0 ? std::min(t, node.synced_start_ns) : t;
  std::erase_if(node.signals, [cutoff](const Signal& s) { return s.end_ns <= cutoff; });
}

void Network::Impl::DcfJammerOn(TimeNs t, int jammer_node) {
  const JammerConfig& jc = config_.jammers[jammer_node - node_count_];
  const std::uint32_t slot = NewFrame();
  Frame& f = frames_[slot];
  f.sender = jammer_node;
  f.jammer = true;
  f.enqueue_ns = f.head_ns = f.tx_start_ns = t;
  f.duration_ns = std::max<TimeNs>(
      1, static_cast<TimeNs>(std::llround(jc.duty_cycle * static_cast<double>(jc.period_ns))));
  DcfRadiate(t, slot);
  Release(slot);
  if (t + jc.period_ns < jc.stop_ns) {
    queue_.Schedule(t + jc.period_ns, EventData{EventKind::kJammerOn, jammer_node});
  }
}

void Network::Impl::UpdateCca(TimeNs t, int n) {
  NodeState& node = nodes_[n];
  double energy_mw = 0;
  for (const Signal& s : node.strong) energy_mw += s.power_mw;
  const bool busy = node.transmitting || node.synced_uid != 0 || energy_mw >= cca_mw_;
  if (busy == node.busy) return;
  node.busy = busy;
  if (busy) {
    node.busy_since_ns = t;
    DcfOnBusy(t, n);
  } else {
    node.stats.busy_ns += t - node.busy_since_ns;
    DcfOnIdle(t, n);
  }
}

void Network::Impl::DcfRxStart(TimeNs t, int r, std::uint32_t slot, double power_mw,
                               RxCounters* link) {
  NodeState& node = nodes_[r];
  Frame& f = frames_[slot];
  node.strong.push_back(Signal{f.uid, t, t + f.duration_ns, power_mw});
  if (!f.jammer) {
    if (!node.radio_on) {
      CountLost(link, r, &RxCounters::lost_radio_off);
    } else if (node.transmitting) {
      CountLost(link, r, &RxCounters::lost_rx_busy_tx);
    } else if (node.synced_uid != 0) {
      const DcfParams& d = config_.dcf;
      const bool capture =
          d.capture && t - node.synced_start_ns <= d.capture_window_ns &&
          MwToDbm(power_mw) >= MwToDbm(node.synced_power_mw) + d.capture_threshold_db;
      if (capture) {
        CountLost(node.synced_link, r, &RxCounters::lost_sinr);
        node.synced_uid = 0;
      } else {
        CountLost(link, r, &RxCounters::lost_sinr);  // collision
      }
    }
    if (node.radio_on && !node.transmitting && node.synced_uid == 0) {
      node.synced_uid = f.uid;
      node.synced_frame = slot;
      node.synced_start_ns = t;
      node.synced_end_ns = t + f.duration_ns;
      node.synced_power_mw = power_mw;
      node.synced_link = link;
    }
  }
  UpdateCca(t, r);
}

void Network::Impl::DcfRxEnd(TimeNs t, int r, std::uint32_t slot, std::vector<Delivery>& out) {
  NodeState& node = nodes_[r];
  Frame& f = frames_[slot];
  for (std::size_t i = 0; i < node.strong.size(); ++i) {
    if (node.strong[i].uid == f.uid) {
      node.strong.erase(node.strong.begin() + static_cast<std::ptrdiff_t>(i));
      break;
    }
  }
  if (node.synced_uid == f.uid) {
    node.synced_uid = 0;
    // SINR chunk by chunk: boundaries at the preamble/SIGNAL/data limits
    // and wherever another signal starts or ends.
    const TimeNs s0 = node.synced_start_ns, e0 = node.synced_end_ns;
    const TimeNs header_start = s0 + timing_.preamble_ns;
    const TimeNs data_start = header_start + timing_.signal_ns;
    std::vector<TimeNs>& bounds = scratch_bounds_;
    bounds.clear();
    bounds.push_back(s0);
    bounds.push_back(e0);
    auto add = [&](TimeNs b) {
      if (b > s0 && b < e0) bounds.push_back(b);
    };
    add(header_start);
    add(data_start);
    for (const Signal& s : node.signals) {
      if (s.uid == f.uid || s.end_ns <= s0 || s.start_ns >= e0) continue;
      add(s.start_ns);
      add(s.end_ns);
    }
    std::sort(bounds.begin(), bounds.end());
    bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
    double psr = 1.0;
    double min_sinr = INFINITY;
    for (std::size_t i = 0; i + 1 < bounds.size(); ++i) {
      const TimeNs a = bounds[i], b = bounds[i + 1];
      double interference_mw = 0;
      for (const Signal& s : node.signals) {
        if (s.uid != f.uid && s.start_ns <= a && s.end_ns >= b) interference_mw += s.power_mw;
      }
      const double sinr = node.synced_power_mw / (noise_mw_ + interference_mw);
      min_sinr = std::min(min_sinr, sinr);
      if (b <= header_start) continue;  // preamble: detection only
      const double secs = static_cast<double>(b - a) * 1e-9;
      if (b <= data_start) {
        psr *=
            ChunkSuccessRate(basic_mode_, sinr, secs * static_cast<double>(basic_mode_.rate_bps));
      } else {
        psr *= ChunkSuccessRate(mode_, sinr, secs * static_cast<double>(mode_.rate_bps));
      }
    }
    Rng rng(StreamKey(seed_, f.uid, RandomPurpose::kPacketError, static_cast<std::uint64_t>(r)));
    if (rng.Uniform01() < psr) {
      node.use_eifs = false;
      Deliver(t, r, f, s0 - f.tx_start_ns, MwToDbm(node.synced_power_mw),
              10.0 * std::log10(min_sinr), out, node.synced_link);
    } else {
      node.use_eifs = true;
      CountLost(node.synced_link, r, &RxCounters::lost_sinr);
    }
  }
  UpdateCca(t, r);
  if (node.signals.size() >= 16) PruneSignals(t, node);
  Release(slot);
}

}  // namespace swarmsim::netsim
