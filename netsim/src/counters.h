// The statistics a run accumulates: per node and per directed link (the
// counters behind Network::GetStatistics and radio.csv).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "frame.h"
#include "swarmsim/netsim/statistics.h"

namespace swarmsim::netsim {

// Node and link counters of `node_count` radios.
class Counters {
 public:
  explicit Counters(int node_count);

  // The counters of node `n` (a radio).
  NodeStats& Node(int n) { return nodes_[static_cast<std::size_t>(n)]; }
  const NodeStats& Node(int n) const { return nodes_[static_cast<std::size_t>(n)]; }
  // The counters of link sender -> receiver (both radios), created on first use;
  // the reference stays valid for the run.
  RxCounters& Link(int sender, int receiver);
  // Counts a frame of `sender` lost at `receiver` for `cause`, on the receiver's
  // row and, for a radio sender, on the link.
  void CountLost(int sender, int receiver, std::uint64_t RxCounters::*cause);
  // The same with the link already looked up (null: a jammer, node row only).
  void CountLost(RxCounters* link, int receiver, std::uint64_t RxCounters::*cause);
  // Counts frame `f` delivered to `receiver` with its delays; `link` may be null
  // (then it is looked up).
  void CountDelivered(int receiver, const Frame& f, TimeNs prop_ns, RxCounters* link);
  // The links with a count, sorted by (sender, receiver).
  std::vector<LinkStats> Links() const;

 private:
  int node_count_;
  std::vector<NodeStats> nodes_;
  std::unordered_map<std::uint64_t, RxCounters> links_;  // key sender << 32 | receiver
  // Direct sender x receiver table of links_ entries (node_count_ <= kDenseLinkNodes).
  static constexpr int kDenseLinkNodes = 2048;
  std::vector<std::vector<RxCounters*>> dense_links_;
};

}  // namespace swarmsim::netsim
