// Helpers shared by the netsim network tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "swarmsim/netsim/network.h"
#include "swarmsim/netsim/propagation.h"

namespace swarmsim::netsim::testing {

// One scheduled broadcast.
struct Tx {
  TimeNs t_ns;
  int node;
  int bytes;
};

// Feeds `txs` into `net` in 10 ms windows up to `end_ns`; returns every delivery.
inline std::vector<Delivery> Drive(Network& net, std::vector<Tx> txs, TimeNs end_ns) {
  std::stable_sort(txs.begin(), txs.end(),
                   [](const Tx& a, const Tx& b) { return a.t_ns < b.t_ns; });
  std::vector<Delivery> out;
  std::size_t i = 0;
  for (TimeNs t = net.Now(); t < end_ns; t += 10 * kNsPerMs) {
    const TimeNs t_end = std::min(end_ns, t + 10 * kNsPerMs);
    while (i < txs.size() && txs[i].t_ns < t_end) {
      net.Transmit(txs[i].t_ns, txs[i].node, std::vector<std::uint8_t>(txs[i].bytes, 0xab));
      ++i;
    }
    net.AdvanceTo(t_end, out);
  }
  return out;
}

// Periodic broadcasts of `node` every `period_ns` from `offset_ns`, `count` of them.
inline void Periodic(std::vector<Tx>& txs, int node, TimeNs offset_ns, TimeNs period_ns, int count,
                     int bytes = 100) {
  for (int k = 0; k < count; ++k) txs.push_back(Tx{offset_ns + k * period_ns, node, bytes});
}

// Deliveries from sender to receiver.
inline int Count(const std::vector<Delivery>& ds, int sender, int receiver) {
  return static_cast<int>(std::count_if(ds.begin(), ds.end(), [&](const Delivery& d) {
    return d.sender == sender && d.receiver == receiver;
  }));
}

// A dcf_80211 config with log-distance propagation and no randomness in the
// channel; `sync_dbm` sets both sensitivity and preamble detection.
inline ChannelConfig DcfConfig(double sync_dbm = -82.0) {
  ChannelConfig c;
  c.model = ChannelModel::kDcf80211;
  c.dcf.preamble_detection_dbm = sync_dbm;
  c.dcf.sensitivity_dbm = std::min(-101.0, sync_dbm);
  c.dcf.queue_packets = 500;
  return c;
}

// Noise power of `c`, dBm.
inline double NoiseOf(const ChannelConfig& c) {
  return NoiseDbm(TimingOf(c.dcf.standard).bandwidth_hz, c.dcf.noise_figure_db);
}

// Distance at which log-distance gives received power `dbm` for `c`.
inline double DistanceForDbm(const ChannelConfig& c, double dbm) {
  const double budget = c.dcf.tx_power_dbm + c.dcf.tx_gain_dbi + c.dcf.rx_gain_dbi - dbm;
  return std::pow(10.0,
                  (budget - c.propagation.reference_loss_db) / (10.0 * c.propagation.exponent));
}

}  // namespace swarmsim::netsim::testing
