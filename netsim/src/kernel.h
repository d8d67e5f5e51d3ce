// What every channel model shares with the Network that drives it: the event
// queue (the clock), the frames, the radios' positions and the statistics.
// The data half of the channel's model/data split; owned by the Network.
#pragma once

#include <cstdint>
#include <vector>

#include "counters.h"
#include "event.h"
#include "frame.h"
#include "swarmsim/netsim/event_queue.h"
#include "swarmsim/netsim/network.h"

namespace swarmsim::netsim {

// The shared state of one Network.
struct Kernel {
  // `node_count` radios at the origin, for scenario seed `seed`.
  Kernel(int node_count, std::uint64_t seed);

  // Appends the delivery of frame `f` to `receiver` (reception ended at t_rx_ns)
  // to the running AdvanceTo's output and counts it; `link` may be null.
  void Deliver(TimeNs t_rx_ns, int receiver, const Frame& f, TimeNs prop_ns, double rx_dbm,
               double sinr_db, RxCounters* link = nullptr);

  const int node_count;                  // radios
  const std::uint64_t seed;              // scenario seed of every random stream
  EventQueue<Event> queue;               // the clock and what happens next
  FramePool frames;                      // frames queued or on the air
  Counters counters;                     // statistics
  std::vector<Vec3> positions;           // (node_count) ENU positions of the radios [m]
  std::uint64_t position_epoch = 1;      // increases whenever a position changes
  std::vector<Delivery>* out = nullptr;  // output of the running AdvanceTo; null outside it
};

}  // namespace swarmsim::netsim
