#include "counters.h"

#include <algorithm>

namespace swarmsim::netsim {

Counters::Counters(int node_count)
    : node_count_(node_count), nodes_(static_cast<std::size_t>(node_count)) {}

RxCounters& Counters::Link(int sender, int receiver) {
  const std::uint64_t key =
      (static_cast<std::uint64_t>(sender) << 32) | static_cast<std::uint32_t>(receiver);
  if (node_count_ > kDenseLinkNodes) return links_[key];
  if (dense_links_.empty()) dense_links_.resize(static_cast<std::size_t>(node_count_));
  auto& row = dense_links_[static_cast<std::size_t>(sender)];
  if (row.empty()) row.assign(static_cast<std::size_t>(node_count_), nullptr);
  RxCounters*& p = row[static_cast<std::size_t>(receiver)];
  if (p == nullptr) p = &links_[key];
  return *p;
}

void Counters::CountLost(int sender, int receiver, std::uint64_t RxCounters::*cause) {
  ++(Node(receiver).rx.*cause);
  if (sender < node_count_) ++(Link(sender, receiver).*cause);
}

void Counters::CountLost(RxCounters* link, int receiver, std::uint64_t RxCounters::*cause) {
  ++(Node(receiver).rx.*cause);
  if (link != nullptr) ++(link->*cause);
}

void Counters::CountDelivered(int receiver, const Frame& f, TimeNs prop_ns, RxCounters* link) {
  const TimeNs queueing = f.head_ns - f.enqueue_ns;
  const TimeNs access = f.tx_start_ns - f.head_ns;
  if (link == nullptr) link = &Link(f.sender, receiver);
  for (RxCounters* c : {&Node(receiver).rx, link}) {
    ++c->delivered;
    c->queueing_ns += queueing;
    c->access_ns += access;
    c->airtime_ns += f.duration_ns;
    c->propagation_ns += prop_ns;
  }
}

std::vector<LinkStats> Counters::Links() const {
  std::vector<LinkStats> links;
  links.reserve(links_.size());  // one link per pair that heard each other: count squared
  for (const auto& [key, k] : links_) {
    if (k.delivered + k.lost_range + k.lost_sinr + k.lost_rx_busy_tx + k.lost_radio_off == 0)
      continue;
    links.push_back(LinkStats{static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu), k});
  }
  std::sort(links.begin(), links.end(), [](const LinkStats& a, const LinkStats& b) {
    return a.sender != b.sender ? a.sender < b.sender : a.receiver < b.receiver;
  });
  return links;
}

}  // namespace swarmsim::netsim
