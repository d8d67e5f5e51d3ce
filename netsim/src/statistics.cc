#include "swarmsim/netsim/statistics.h"

#include <cstdio>

namespace swarmsim::netsim {
namespace {

void WriteRx(std::ostream& out, const RxCounters& rx) {
  out << rx.delivered << ',' << rx.lost_range << ',' << rx.lost_sinr << ','
      << rx.lost_rx_busy_tx << ',' << rx.lost_radio_off;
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
