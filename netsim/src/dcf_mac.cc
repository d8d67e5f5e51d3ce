#include "dcf_mac.h"

#include <algorithm>

#include "swarmsim/netsim/streams.h"

namespace swarmsim::netsim {

DcfMac::DcfMac(int node, const DcfMacConfig& config, Kernel& kernel, OfdmPhy& phy)
    : node_(node),
      config_(config),
      kernel_(kernel),
      phy_(phy),
      backoff_rng_(kernel.seed, StreamComponent::kNetsim, NetsimPurpose::kBackoff,
                   static_cast<std::uint64_t>(node)) {}

int DcfMac::DrawBackoff() {
  return static_cast<int>(backoff_rng_.UniformInt(static_cast<std::uint64_t>(config_.cw_min) + 1));
}

void DcfMac::Enqueue(TimeNs t, std::uint32_t slot) {
  NodeStats& stats = kernel_.counters.Node(node_);
  if (!phy_.RadioOn()) {
    ++stats.lost_tx_radio_off;
    kernel_.frames.Release(slot);
    return;
  }
  if (static_cast<int>(queue_.size()) >= config_.queue_packets) {
    ++stats.lost_queue_full;
    kernel_.frames.Release(slot);
    return;
  }
  ++stats.enqueued;
  const bool was_empty = queue_.empty();
  queue_.push_back(slot);
  if (was_empty && !phy_.Transmitting()) {
    kernel_.frames[slot].head_ns = t;
    if (backoff_ < 0) StartAccess(t);
  }
}

void DcfMac::StartAccess(TimeNs t) {
  if (phy_.Busy()) {
    backoff_ = DrawBackoff();
    draw_on_busy_ = false;
  } else {
    // Idle medium: go when it has been idle for the IFS; if it turns busy
    // first, a backoff is drawn (NotifyCcaBusy).
    backoff_ = 0;
    draw_on_busy_ = true;
    ScheduleAccess(t);
  }
}

void DcfMac::ScheduleAccess(TimeNs t) {
  const TimeNs at = std::max(t, idle_since_ns_ + ifs_ns_ + backoff_ * config_.slot_ns);
  access_ = kernel_.queue.Schedule(at, Event{EventKind::kAccess, node_});
}

void DcfMac::Access(TimeNs t) {
  access_ = {};
  backoff_ = -1;
  draw_on_busy_ = false;
  if (!phy_.RadioOn() || queue_.empty()) return;  // post-transmission backoff done
  in_flight_ = queue_.front();
  queue_.pop_front();
  ++kernel_.counters.Node(node_).sent;
  phy_.StartTx(t, in_flight_);
}

void DcfMac::NotifyCcaBusy(TimeNs t) {
  if (!access_.Valid()) return;
  kernel_.queue.Cancel(access_);
  access_ = {};
  const TimeNs counting_from = idle_since_ns_ + ifs_ns_;
  if (t > counting_from) {
    const auto slots = static_cast<int>((t - counting_from) / config_.slot_ns);
    backoff_ -= std::min(slots, backoff_);
  } else if (draw_on_busy_) {
    backoff_ = DrawBackoff();
  }
  draw_on_busy_ = false;
}

void DcfMac::NotifyCcaIdle(TimeNs t) {
  idle_since_ns_ = t;
  ifs_ns_ = use_eifs_ ? config_.eifs_ns : config_.aifs_ns;
  use_eifs_ = false;
  if (phy_.RadioOn() && backoff_ >= 0 && !phy_.Transmitting() && !access_.Valid())
    ScheduleAccess(t);
}

void DcfMac::NotifyRxEndOk(TimeNs t, const Reception& rx) {
  use_eifs_ = false;
  kernel_.Deliver(t, node_, kernel_.frames[rx.frame], rx.prop_ns, rx.rx_power_dbm, rx.min_sinr_db,
                  rx.link);
}

void DcfMac::NotifyRxEndError(TimeNs) { use_eifs_ = true; }

void DcfMac::NotifyTxEnd(TimeNs t) {
  kernel_.frames.Release(in_flight_);  // the queue's reference
  if (!queue_.empty()) kernel_.frames[queue_.front()].head_ns = t;
  if (phy_.RadioOn()) {
    backoff_ = DrawBackoff();  // post-transmission backoff, CW = CWmin
    draw_on_busy_ = false;
  }
}

void DcfMac::NotifyOff(TimeNs) {
  for (std::uint32_t slot : queue_) {
    ++kernel_.counters.Node(node_).lost_tx_radio_off;
    kernel_.frames.Release(slot);
  }
  queue_.clear();
  if (access_.Valid()) kernel_.queue.Cancel(access_);
  access_ = {};
  backoff_ = -1;
  draw_on_busy_ = false;
}

void DcfMac::NotifyOn(TimeNs t) {
  if (!phy_.Busy()) {
    idle_since_ns_ = t;  // must sense the medium for an IFS first
    ifs_ns_ = config_.aifs_ns;
  }
}

}  // namespace swarmsim::netsim
