// The events of the channel's discrete-event kernel: plain values the EventQueue
// orders by (time, uid). The Network handles the input events; a channel model
// handles its own.
#pragma once

#include <cstdint>

#include "swarmsim/netsim/statistics.h"

namespace swarmsim::netsim {

// What an event does.
enum class EventKind : std::uint8_t {
  // Inputs (Network).
  kSetPositions,  // apply the oldest pending SetPositions
  kTransmit,      // hand frame `frame` to the MAC of `node`
  kRadioOn,       // switch node's radio on
  kRadioOff,      // switch node's radio off
  // dcf_80211 (DcfChannel).
  kAccess,    // the backoff / IFS of `node` is complete
  kTxEnd,     // `node` finished sending `frame`
  kRxStart,   // signal `frame` (>= the sync threshold) reaches `node` with `power_mw`
  kRxEnd,     // that signal ends at `node`
  kJammerOn,  // jammer `node` (index >= the node count) switches on
  // ideal and range (LatencyChannel).
  kLatencyDeliver,  // deliver `frame` to its receivers
  // ardusim_80211a (ArdusimChannel).
  kArdusimTry,  // `node` tries to start its head frame
  kArdusimEnd,  // `frame` ends: decide at every receiver
};

// One event. Plain data: copied into and out of the queue.
struct Event {
  EventKind kind;              // what happens
  std::int32_t node = 0;       // node (or jammer) index
  std::uint32_t frame = 0;     // slot in the FramePool
  double power_mw = 0;         // kRxStart/kRxEnd: received power [mW]
  RxCounters* link = nullptr;  // kRxStart/kRxEnd: statistics of the link; null for a jammer
};

}  // namespace swarmsim::netsim
