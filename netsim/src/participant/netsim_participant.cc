#include "netsim_participant.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "swarmsim/core/output_file.h"
#include "swarmsim/fault_t.hpp"
#include "swarmsim/interface/channels.h"
#include "swarmsim/radio_rx_batch_t.hpp"
#include "swarmsim/radio_tx_batch_t.hpp"
#include "swarmsim/swarm_state_t.hpp"

namespace swarmsim::netsim {

namespace {

// How long a sent packet's enqueue time is kept for its receptions [ns].
constexpr std::int64_t kSentMemoryNs = 60'000'000'000;

std::vector<Vec3> PositionsOf(const swarm_state_t& state, int n) {
  std::vector<Vec3> positions(static_cast<std::size_t>(n), Vec3::Zero());
  for (const uav_state_t& u : state.uavs) {
    if (u.id < 0 || u.id >= n) continue;
    positions[static_cast<std::size_t>(u.id)] = ToVec3(u.truth.position_m);
  }
  return positions;
}

}  // namespace

NetsimParticipant::NetsimParticipant(std::unique_ptr<Network> network, std::string model_name,
                                     std::vector<RadioSwitch> switches, std::string radio_csv)
    : network_(std::move(network)),
      model_name_(std::move(model_name)),
      switches_(std::move(switches)),
      radio_csv_(std::move(radio_csv)),
      sent_at_(static_cast<std::size_t>(network_->NodeCount())) {
  std::stable_sort(switches_.begin(), switches_.end(),
                   [](const RadioSwitch& a, const RadioSwitch& b) { return a.t_ns < b.t_ns; });
}

std::vector<std::string> NetsimParticipant::Subscriptions() const {
  return {std::string(channels::kRadioTx), std::string(channels::kSwarmState),
          std::string(channels::kFaults)};
}

void NetsimParticipant::Step(const cosim::Window& window, const cosim::Inputs& inputs,
                             cosim::Outbox& out) {
  const int n = network_->NodeCount();
  const std::int64_t dt = window.t_end_ns - window.t_begin_ns;
  // The inputs are those of the previous window [t_begin - dt, t_begin).
  const std::int64_t from_ns = std::max<std::int64_t>(0, window.t_begin_ns - dt);
  std::vector<Pending> pending;
  std::int64_t index = 0;
  for (const cosim::Message& m : inputs.On(std::string(channels::kRadioTx))) {
    for (radio_packet_t& p : m.Decode<radio_tx_batch_t>().packets) {
      if (p.src < 0 || p.src >= n) continue;
      pending.push_back({std::max(p.t_ns, from_ns), 1, p.src, index++, std::move(p.data)});
    }
  }
  for (const cosim::Message& m : inputs.On(std::string(channels::kFaults))) {
    fault_t f = m.Decode<fault_t>();
    if ((f.kind == "radio_off" || f.kind == "radio_on") && f.uav >= 0 && f.uav < n) {
      switches_.push_back({std::max(f.at_ns, from_ns), f.uav, f.kind == "radio_on"});
    }
  }
  std::stable_sort(switches_.begin(), switches_.end(),
                   [](const RadioSwitch& a, const RadioSwitch& b) { return a.t_ns < b.t_ns; });
  while (!switches_.empty() && switches_.front().t_ns < window.t_begin_ns) {
    const RadioSwitch& s = switches_.front();
    pending.push_back({std::max(s.t_ns, from_ns), 0, s.uav, index++, {}, s.on});
    switches_.erase(switches_.begin());
  }
  std::optional<std::vector<Vec3>> latest;
  for (const cosim::Message& m : inputs.On(std::string(channels::kSwarmState))) {
    m.DecodeInto(&state_);
    latest = PositionsOf(state_, n);
  }
  // The window runs with the positions at its start (the state published one step earlier);
  // the very first window has only the state at its end.
  if (!positions_) positions_ = latest;
  if (window.step > 0) {
    if (positions_) network_->SetPositions(from_ns, *positions_);
    Run(from_ns, window.t_begin_ns, std::move(pending), out, window.t_begin_ns);
  }
  if (latest) positions_ = std::move(latest);
  if (window.final && !radio_csv_.empty()) {
    std::ostringstream csv;
    WriteStatisticsCsv(csv, network_->GetStatistics());
    WriteFileAtomically(radio_csv_, csv.str());  // throws OutputError: the run fails
  }
}

void NetsimParticipant::Run(std::int64_t t_begin_ns, std::int64_t t_end_ns,
                            std::vector<Pending> pending, cosim::Outbox& out,
                            std::int64_t publish_ns) {
  std::sort(pending.begin(), pending.end(), [](const Pending& a, const Pending& b) {
    return std::tie(a.t_ns, a.order, a.uav, a.index) < std::tie(b.t_ns, b.order, b.uav, b.index);
  });
  for (Pending& p : pending) {
    if (p.order == 0) {
      network_->SetRadioEnabled(p.t_ns, p.uav, p.on);
      continue;
    }
    std::uint64_t seq = network_->Transmit(p.t_ns, p.uav, std::move(p.payload));
    auto& sent = sent_at_[static_cast<std::size_t>(p.uav)];
    sent.emplace_back(seq, p.t_ns);
    while (!sent.empty() && sent.front().second < t_begin_ns - kSentMemoryNs) sent.pop_front();
  }
  std::vector<Delivery>& deliveries = deliveries_;
  deliveries.clear();
  network_->AdvanceTo(t_end_ns, deliveries);
  radio_rx_batch_t& batch = rx_batch_;
  batch.receptions.resize(deliveries.size());  // keeps each reception's payload storage
  for (std::size_t k = 0; k < deliveries.size(); ++k) {
    const Delivery& d = deliveries[k];
    const auto& sent = sent_at_[static_cast<std::size_t>(d.sender)];
    auto it =
        std::lower_bound(sent.begin(), sent.end(), d.seq,
                         [](const auto& entry, std::uint64_t seq) { return entry.first < seq; });
    radio_reception_t& rx = batch.receptions[k];
    rx.t_tx_ns = it != sent.end() && it->first == d.seq ? it->second : d.t_rx_ns;
    rx.t_rx_ns = d.t_rx_ns;
    rx.src = d.sender;
    rx.dst = d.receiver;
    rx.rx_power_dbm = std::isfinite(d.rx_power_dbm) ? d.rx_power_dbm : 0.0;
    rx.sinr_db = std::isfinite(d.sinr_db) ? d.sinr_db : 0.0;
    rx.data.assign(d.Bytes().begin(), d.Bytes().end());
    rx.size = static_cast<std::int32_t>(rx.data.size());
  }
  if (!batch.receptions.empty()) {
    batch.n_receptions = static_cast<std::int32_t>(batch.receptions.size());
    out.Publish(channels::kRadioRx, publish_ns, batch);
  }
}

nlohmann::json NetsimParticipant::Metrics() const {
  Statistics stats = network_->GetStatistics();
  std::uint64_t enqueued = 0, sent = 0, queue_full = 0, delivered = 0, range = 0, sinr = 0,
                busy = 0, off = 0;
  double delay_ns = 0;
  for (const NodeStats& s : stats.nodes) {
    enqueued += s.enqueued;
    sent += s.sent;
    queue_full += s.lost_queue_full;
    delivered += s.rx.delivered;
    range += s.rx.lost_range;
    sinr += s.rx.lost_sinr;
    busy += s.rx.lost_rx_busy_tx;
    off += s.rx.lost_radio_off;
    delay_ns += static_cast<double>(s.rx.queueing_ns + s.rx.access_ns + s.rx.airtime_ns +
                                    s.rx.propagation_ns);
  }
  const std::uint64_t heard = delivered + range + sinr + busy + off;
  return {{"model", model_name_},
          {"frames_enqueued", enqueued},
          {"frames_sent", sent},
          {"lost_queue_full", queue_full},
          {"receptions", delivered},
          {"lost_range", range},
          {"lost_sinr", sinr},
          {"lost_rx_busy_tx", busy},
          {"lost_radio_off", off},
          {"delivery_ratio",
           heard > 0 ? static_cast<double>(delivered) / static_cast<double>(heard) : 0.0},
          {"mean_delay_ms", delivered > 0 ? delay_ns / static_cast<double>(delivered) / 1e6 : 0.0},
          {"events", network_->EventCount()}};
}

}  // namespace swarmsim::netsim
