#include "kernel.h"

namespace swarmsim::netsim {

Kernel::Kernel(int node_count_in, std::uint64_t seed_in)
    : node_count(node_count_in),
      seed(seed_in),
      counters(node_count_in),
      positions(static_cast<std::size_t>(node_count_in), Vec3::Zero()) {}

void Kernel::Deliver(TimeNs t_rx_ns, int receiver, const Frame& f, TimeNs prop_ns, double rx_dbm,
                     double sinr_db, RxCounters* link) {
  out->push_back(Delivery{receiver, f.sender, t_rx_ns, f.seq, f.payload, rx_dbm, sinr_db});
  counters.CountDelivered(receiver, f, prop_ns, link);
}

}  // namespace swarmsim::netsim
