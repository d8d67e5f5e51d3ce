#include "ideal_netsim.h"

#include <algorithm>
#include <fstream>

#include "swarmsim/interface/channels.h"
#include "swarmsim/radio_rx_batch_t.hpp"
#include "swarmsim/radio_tx_batch_t.hpp"

namespace swarmsim::netsim {

IdealNetsim::IdealNetsim(int uav_count, std::int64_t latency_ns, std::string radio_csv)
    : uav_count_(uav_count), latency_ns_(latency_ns), radio_csv_(std::move(radio_csv)) {}

std::vector<std::string> IdealNetsim::Subscriptions() const { return {std::string(channels::kRadioTx)}; }

void IdealNetsim::Step(const cosim::Window& window, const cosim::Inputs& inputs, cosim::Outbox& out) {
  for (const cosim::Message& m : inputs.On(std::string(channels::kRadioTx))) {
    for (const radio_packet_t& p : m.Decode<radio_tx_batch_t>().packets) {
      ++packets_sent_;
      for (std::int32_t dst = 0; dst < uav_count_; ++dst) {
        if (dst == p.src || (p.dst >= 0 && p.dst != dst)) continue;
        radio_reception_t rx{p.t_ns, p.t_ns + latency_ns_, p.src, dst, 0.0, 0.0, p.size, p.data};
        in_flight_.push_back(std::move(rx));
        ++links_[{p.src, dst}].sent;
      }
    }
  }
  // Inputs cover the previous window, so the channel is complete up to this window's start.
  auto due = std::stable_partition(in_flight_.begin(), in_flight_.end(), [&](const radio_reception_t& rx) {
    return rx.t_rx_ns < window.t_begin_ns;
  });
  radio_rx_batch_t batch;
  batch.receptions.assign(std::make_move_iterator(in_flight_.begin()), std::make_move_iterator(due));
  in_flight_.erase(in_flight_.begin(), due);
  std::sort(batch.receptions.begin(), batch.receptions.end(), [](const auto& a, const auto& b) {
    if (a.t_rx_ns != b.t_rx_ns) return a.t_rx_ns < b.t_rx_ns;
    return a.dst != b.dst ? a.dst < b.dst : a.src < b.src;
  });
  for (const radio_reception_t& rx : batch.receptions) {
    LinkStats& link = links_[{rx.src, rx.dst}];
    ++link.delivered;
    link.delay_sum_ns += static_cast<double>(rx.t_rx_ns - rx.t_tx_ns);
  }
  receptions_ += static_cast<std::int64_t>(batch.receptions.size());
  if (!batch.receptions.empty()) {
    batch.n_receptions = static_cast<std::int32_t>(batch.receptions.size());
    out.Publish(channels::kRadioRx, window.t_begin_ns, batch);
  }
  if (window.final) WriteRadioCsv();
}

void IdealNetsim::WriteRadioCsv() const {
  std::ofstream csv(radio_csv_);
  csv << "src,dst,sent,delivered,lost,delivery_ratio,mean_delay_ms\n";
  for (const auto& [link, s] : links_) {
    char row[160];
    std::snprintf(row, sizeof row, "%d,%d,%lld,%lld,%lld,%.6f,%.6f\n", link.first, link.second,
                  static_cast<long long>(s.sent), static_cast<long long>(s.delivered),
                  static_cast<long long>(s.sent - s.delivered),
                  s.sent > 0 ? static_cast<double>(s.delivered) / static_cast<double>(s.sent) : 0.0,
                  s.delivered > 0 ? s.delay_sum_ns / static_cast<double>(s.delivered) / 1e6 : 0.0);
    csv << row;
  }
}

nlohmann::json IdealNetsim::Metrics() const {
  return {{"model", "ideal"}, {"packets_sent", packets_sent_}, {"receptions", receptions_},
          {"in_flight_at_end", in_flight_.size()}};
}

}  // namespace swarmsim::netsim
