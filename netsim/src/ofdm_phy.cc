#include "ofdm_phy.h"

#include <algorithm>
#include <cmath>

#include "swarmsim/core/random.h"
#include "swarmsim/netsim/error_model.h"
#include "swarmsim/netsim/propagation.h"
#include "swarmsim/netsim/streams.h"

namespace swarmsim::netsim {

void OfdmPhy::StartTx(TimeNs t, std::uint32_t slot) {
  Frame& f = kernel_.frames[slot];
  f.tx_start_ns = t;
  f.duration_ns =
      FrameDurationNs(config_.standard, config_.mode,
                      static_cast<std::int64_t>(f.payload->size()) + config_.mac_overhead_bytes);
  transmitting_ = true;
  if (synced_uid_ != 0) {  // half duplex: abandon the reception
    kernel_.counters.CountLost(synced_link_, node_, &RxCounters::lost_rx_busy_tx);
    synced_uid_ = 0;
  }
  UpdateCca(t);
  medium_.Radiate(t, slot);
  kernel_.frames.AddRef(slot);  // the kTxEnd event's
  kernel_.queue.Schedule(t + f.duration_ns, Event{EventKind::kTxEnd, node_, slot});
}

void OfdmPhy::TxEnd(TimeNs t, std::uint32_t slot) {
  transmitting_ = false;
  listener_->NotifyTxEnd(t);
  kernel_.frames.Release(slot);
  UpdateCca(t);
}

void OfdmPhy::TurnOff(TimeNs t) {
  if (!radio_on_) return;
  radio_on_ = false;
  listener_->NotifyOff(t);
  if (synced_uid_ != 0) {
    kernel_.counters.CountLost(synced_link_, node_, &RxCounters::lost_radio_off);
    synced_uid_ = 0;
    UpdateCca(t);
  }
}

void OfdmPhy::TurnOn(TimeNs t) {
  if (radio_on_) return;
  radio_on_ = true;
  listener_->NotifyOn(t);
}

void OfdmPhy::AddSignal(TimeNs t, const Signal& signal) {
  if (signals_.size() >= 16) PruneSignals(t);
  signals_.push_back(signal);
}

void OfdmPhy::PruneSignals(TimeNs t) {
  const TimeNs cutoff = synced_uid_ != 0 ? std::min(t, synced_start_ns_) : t;
  std::erase_if(signals_, [cutoff](const Signal& s) { return s.end_ns <= cutoff; });
}

void OfdmPhy::UpdateCca(TimeNs t) {
  double energy_mw = 0;
  for (const Signal& s : strong_) energy_mw += s.power_mw;
  const bool busy = transmitting_ || synced_uid_ != 0 || energy_mw >= config_.cca_mw;
  if (busy == busy_) return;
  busy_ = busy;
  if (busy) {
    busy_since_ns_ = t;
    listener_->NotifyCcaBusy(t);
  } else {
    kernel_.counters.Node(node_).busy_ns += t - busy_since_ns_;
    listener_->NotifyCcaIdle(t);
  }
}

void OfdmPhy::RxStart(TimeNs t, std::uint32_t slot, double power_mw, RxCounters* link) {
  const Frame& f = kernel_.frames[slot];
  strong_.push_back(Signal{f.uid, t, t + f.duration_ns, power_mw});
  if (!f.jammer) {
    if (!radio_on_) {
      kernel_.counters.CountLost(link, node_, &RxCounters::lost_radio_off);
    } else if (transmitting_) {
      kernel_.counters.CountLost(link, node_, &RxCounters::lost_rx_busy_tx);
    } else if (synced_uid_ != 0) {
      const bool capture =
          config_.capture && t - synced_start_ns_ <= config_.capture_window_ns &&
          MwToDbm(power_mw) >= MwToDbm(synced_power_mw_) + config_.capture_threshold_db;
      if (capture) {
        kernel_.counters.CountLost(synced_link_, node_, &RxCounters::lost_sinr);
        synced_uid_ = 0;
      } else {
        kernel_.counters.CountLost(link, node_, &RxCounters::lost_sinr);  // collision
      }
    }
    if (radio_on_ && !transmitting_ && synced_uid_ == 0) {
      synced_uid_ = f.uid;
      synced_start_ns_ = t;
      synced_end_ns_ = t + f.duration_ns;
      synced_power_mw_ = power_mw;
      synced_link_ = link;
      listener_->NotifyRxStart(t, f.duration_ns);
    }
  }
  UpdateCca(t);
}

void OfdmPhy::RxEnd(TimeNs t, std::uint32_t slot) {
  const Frame& f = kernel_.frames[slot];
  for (std::size_t i = 0; i < strong_.size(); ++i) {
    if (strong_[i].uid == f.uid) {
      strong_.erase(strong_.begin() + static_cast<std::ptrdiff_t>(i));
      break;
    }
  }
  if (synced_uid_ == f.uid) {
    synced_uid_ = 0;
    // SINR chunk by chunk: boundaries at the preamble/SIGNAL/data limits and
    // wherever another signal starts or ends.
    const TimeNs s0 = synced_start_ns_, e0 = synced_end_ns_;
    const TimeNs header_start = s0 + config_.timing.preamble_ns;
    const TimeNs data_start = header_start + config_.timing.signal_ns;
    std::vector<TimeNs>& bounds = scratch_;
    bounds.clear();
    bounds.push_back(s0);
    bounds.push_back(e0);
    const auto add = [&](TimeNs b) {
      if (b > s0 && b < e0) bounds.push_back(b);
    };
    add(header_start);
    add(data_start);
    for (const Signal& s : signals_) {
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
      for (const Signal& s : signals_) {
        if (s.uid != f.uid && s.start_ns <= a && s.end_ns >= b) interference_mw += s.power_mw;
      }
      const double sinr = synced_power_mw_ / (config_.noise_mw + interference_mw);
      min_sinr = std::min(min_sinr, sinr);
      if (b <= header_start) continue;  // preamble: detection only
      const double secs = NsToSeconds(b - a);
      const OfdmMode& mode = b <= data_start ? config_.basic_mode : config_.mode;
      psr *= ChunkSuccessRate(mode, sinr, secs * static_cast<double>(mode.rate_bps));
    }
    // A draw in [0, 1) is below a success rate of 1 whatever it is: not drawn.
    const auto draw = [&] {
      return RandomStream(kernel_.seed, StreamComponent::kNetsim, NetsimPurpose::kPacketError,
                          static_cast<std::uint64_t>(node_), f.uid)
          .Uniform();
    };
    if (psr == 1.0 || draw() < psr) {
      listener_->NotifyRxEndOk(t, Reception{slot, s0 - f.tx_start_ns, MwToDbm(synced_power_mw_),
                                            10.0 * std::log10(min_sinr), synced_link_});
    } else {
      listener_->NotifyRxEndError(t);
      kernel_.counters.CountLost(synced_link_, node_, &RxCounters::lost_sinr);
    }
  }
  UpdateCca(t);
  if (signals_.size() >= 16) PruneSignals(t);
  kernel_.frames.Release(slot);
}

}  // namespace swarmsim::netsim
