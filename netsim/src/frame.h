// Frames on the air or queued, in a pool of slots with reference counts: every
// queue entry and pending event that names a frame holds one reference.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "swarmsim/netsim/network.h"

namespace swarmsim::netsim {

// One frame (or jammer burst).
struct Frame {
  std::uint64_t uid = 0;                          // unique over the run, from 1
  int sender = 0;                                 // node index; >= the node count for a jammer
  std::uint64_t seq = 0;                          // the sender's sequence number
  Payload payload;                                // bytes (null for a jammer)
  bool jammer = false;                            // a jammer burst: interferes, is never received
  TimeNs enqueue_ns = 0;                          // handed to Transmit()
  TimeNs head_ns = 0;                             // reached the head of the sender's queue
  TimeNs tx_start_ns = 0;                         // put on the air
  TimeNs duration_ns = 0;                         // airtime
  int refs = 0;                                   // queue entries and pending events holding it
  std::vector<std::pair<int, double>> receivers;  // ideal/range/ardusim: (node, distance m)
  std::vector<char> rx_overflow;                  // ardusim: the receiver's buffer overflowed
};

// The frames of a run; slots are reused once their last reference is released.
class FramePool {
 public:
  // A fresh frame with a new uid and one reference; returns its slot.
  std::uint32_t New();
  // Adds `count` references to the frame in `slot`.
  void AddRef(std::uint32_t slot, int count = 1) { frames_[slot].refs += count; }
  // Drops one reference; the slot is freed with the last.
  void Release(std::uint32_t slot);
  // The frame in `slot` (valid until the next New()).
  Frame& operator[](std::uint32_t slot) { return frames_[slot]; }
  const Frame& operator[](std::uint32_t slot) const { return frames_[slot]; }

 private:
  std::vector<Frame> frames_;
  std::vector<std::uint32_t> free_;
  std::uint64_t next_uid_ = 1;
};

}  // namespace swarmsim::netsim
