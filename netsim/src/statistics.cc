#include "swarmsim/netsim/statistics.h"

#include <cstdio>

namespace swarmsim::netsim {
namespace {

void WriteRx(std::ostream& out, const RxCounters& rx) {
  out << rx.delivered << ',' << rx.lost_range << ',' << rx.lost_sinr << ',' << rx.lost_rx_busy_tx
      << ',' << rx.lost_radio_off;
  for (TimeNs sum : {rx.queueing_ns, rx.access_ns, rx.airtime_ns, rx.propagation_ns}) {
    out << ',';
    if (rx.delivered > 0) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3f",
                    static_cast<double>(sum) / 1e3 / static_cast<double>(rx.delivered));
      out << buf;
    }
  }
}

}  // namespace

StatisticsSummary Summarize(const Statistics& stats) {
  StatisticsSummary s;
  for (const NodeStats& n : stats.nodes) {
    s.enqueued += n.enqueued;
    s.sent += n.sent;
    s.lost_queue_full += n.lost_queue_full;
    s.lost_tx_radio_off += n.lost_tx_radio_off;
    s.rx.delivered += n.rx.delivered;
    s.rx.lost_range += n.rx.lost_range;
    s.rx.lost_sinr += n.rx.lost_sinr;
    s.rx.lost_rx_busy_tx += n.rx.lost_rx_busy_tx;
    s.rx.lost_radio_off += n.rx.lost_radio_off;
    s.rx.queueing_ns += n.rx.queueing_ns;
    s.rx.access_ns += n.rx.access_ns;
    s.rx.airtime_ns += n.rx.airtime_ns;
    s.rx.propagation_ns += n.rx.propagation_ns;
    if (n.observed_ns > 0) s.mean_busy_fraction += static_cast<double>(n.busy_ns) / n.observed_ns;
  }
  if (!stats.nodes.empty()) s.mean_busy_fraction /= static_cast<double>(stats.nodes.size());
  if (s.rx.delivered > 0) {
    s.mean_delay_us = static_cast<double>(s.rx.queueing_ns + s.rx.access_ns + s.rx.airtime_ns +
                                          s.rx.propagation_ns) /
                      1e3 / static_cast<double>(s.rx.delivered);
  }
  return s;
}

void WriteStatisticsCsv(std::ostream& out, const Statistics& stats) {
  out << "kind,sender,receiver,enqueued,sent,lost_queue_full,lost_tx_radio_off,"
         "delivered,lost_range,lost_sinr,lost_rx_busy_tx,lost_radio_off,"
         "mean_queueing_us,mean_access_us,mean_airtime_us,mean_propagation_us,"
         "busy_fraction\n";
  for (std::size_t i = 0; i < stats.nodes.size(); ++i) {
    const NodeStats& n = stats.nodes[i];
    out << "node," << i << ',' << i << ',' << n.enqueued << ',' << n.sent << ','
        << n.lost_queue_full << ',' << n.lost_tx_radio_off << ',';
    WriteRx(out, n.rx);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6f",
                  n.observed_ns > 0 ? static_cast<double>(n.busy_ns) / n.observed_ns : 0.0);
    out << ',' << buf << '\n';
  }
  for (const LinkStats& l : stats.links) {
    out << "link," << l.sender << ',' << l.receiver << ",,,,,";
    WriteRx(out, l.rx);
    out << ",\n";
  }
}

}  // namespace swarmsim::netsim
