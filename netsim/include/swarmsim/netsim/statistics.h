// Per-node and per-link radio statistics and their CSV form (radio.csv).
//
// Loss causes, counted at the receiver for each frame it could have heard:
//   range      received power below the sync threshold (max of sensitivity and
//              preamble detection) but above the interference floor; for
//              range/ardusim: beyond the model's range
//   sinr       frame decoded with errors (SINR chunk by chunk, NIST), lost to
//              another frame the receiver was already locked on (collision),
//              or the ardusim_80211a loss draw / collision detection / receive
//              buffer overflow
//   rx_busy_tx the receiver was transmitting (half duplex)
//   radio_off  the receiver's radio was off
// and at the sender: queue_full (transmit queue at its limit) and
// tx_radio_off (sent while the radio was off, or queued when it went off).
// Receivers below the interference floor are not counted anywhere (they are
// culled), so culling on and off give the same statistics.
// Delays (delivered frames only), summed in ns: queueing = enqueue -> head of
// queue, access = head -> start of transmission (IFS, backoff, deferral),
// airtime = frame duration, propagation = distance / c.
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "swarmsim/core/time.h"

namespace swarmsim::netsim {

// Counters of one receiver or one directed link.
struct RxCounters {
  std::uint64_t delivered = 0;        // frames delivered
  std::uint64_t lost_range = 0;       // below sensitivity / out of range
  std::uint64_t lost_sinr = 0;        // SINR, collision, channel loss draw
  std::uint64_t lost_rx_busy_tx = 0;  // receiver was transmitting
  std::uint64_t lost_radio_off = 0;   // receiver radio off
  TimeNs queueing_ns = 0;             // summed delays of delivered frames
  TimeNs access_ns = 0;
  TimeNs airtime_ns = 0;
  TimeNs propagation_ns = 0;
};

// Statistics of one node.
struct NodeStats {
  std::uint64_t enqueued = 0;           // Transmit() calls accepted into the queue
  std::uint64_t sent = 0;               // frames put on the air
  std::uint64_t lost_queue_full = 0;    // Transmit() refused: queue at its limit
  std::uint64_t lost_tx_radio_off = 0;  // sent or queued while the radio was off
  RxCounters rx;                        // as a receiver
  TimeNs busy_ns = 0;                   // time the medium was busy here (CCA or own tx)
  TimeNs observed_ns = 0;               // time covered by busy_ns
};

// Statistics of one directed link sender -> receiver.
struct LinkStats {
  int sender = 0;    // node index
  int receiver = 0;  // node index
  RxCounters rx;     // frames of sender at receiver
};

// Everything Network::Statistics() returns.
struct Statistics {
  std::vector<NodeStats> nodes;  // indexed by node
  std::vector<LinkStats> links;  // sorted by (sender, receiver); only links with a count
};

// Totals over every node, for run.json.
struct StatisticsSummary {
  std::uint64_t enqueued = 0;  // sum of NodeStats::enqueued
  std::uint64_t sent = 0;      // frames put on the air
  std::uint64_t lost_queue_full = 0;
  std::uint64_t lost_tx_radio_off = 0;
  RxCounters rx;                  // receptions summed over receivers
  double mean_delay_us = 0;       // mean enqueue -> reception of delivered frames (0 if none)
  double mean_busy_fraction = 0;  // mean over nodes
};

// Sums `stats` over nodes.
StatisticsSummary Summarize(const Statistics& stats);

// Writes one header line and one row per node and per link:
//   kind,sender,receiver,enqueued,sent,lost_queue_full,lost_tx_radio_off,
//   delivered,lost_range,lost_sinr,lost_rx_busy_tx,lost_radio_off,
//   mean_queueing_us,mean_access_us,mean_airtime_us,mean_propagation_us,
//   busy_fraction
// kind is "node" (sender = receiver = the node) or "link"; sender-only
// columns and busy_fraction are empty on link rows; means are empty when
// nothing was delivered.
void WriteStatisticsCsv(std::ostream& out, const Statistics& stats);

}  // namespace swarmsim::netsim
