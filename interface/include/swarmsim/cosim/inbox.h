// Data messages received from others, kept by step until they are complete
// against the manifest (the counts announced in READY) and consumed in order.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "swarmsim/cosim/message.h"
#include "swarmsim/cosim_count_t.hpp"

namespace swarmsim::cosim {

/// What one step's publishers announced: one entry per (sender, channel).
using Manifest = std::vector<cosim_count_t>;

/// Sequence numbers missing from one (sender, channel) of a step.
struct Missing {
  std::int32_t sender;             ///< participant id that published them
  std::string channel;             ///< short channel name
  std::vector<std::int32_t> seqs;  ///< missing sequence numbers, ascending
};

/// The messages of one step, per channel, in input order.
class Inputs {
 public:
  /// Messages on `channel`, sorted by (t_ns, sender, seq); empty if none.
  const std::vector<Message>& On(const std::string& channel) const;
  /// Every channel that has messages, in name order.
  const std::map<std::string, std::vector<Message>>& All() const { return by_channel_; }

 private:
  friend class Inbox;
  std::map<std::string, std::vector<Message>> by_channel_;
};

/// Store of received data, deduplicated by (step, sender, channel, seq).
class Inbox {
 public:
  /// `self` is this participant's id: its own messages are not kept.
  explicit Inbox(std::int32_t self) : self_(self) {}

  /// Keeps messages on `channel` from now on (all others are ignored).
  void Watch(const std::string& channel) { watched_.insert(channel); }
  /// Keeps messages on every channel.
  void WatchAll() { watch_all_ = true; }
  /// Whether messages on `channel` are kept.
  bool Watches(const std::string& channel) const {
    return watch_all_ || watched_.count(channel) > 0;
  }

  /// Stores a message; false if it is unwatched, its own, older than the oldest step
  /// still wanted, or a duplicate.
  bool Add(Message message);

  /// What is missing of `step` against `manifest` (entries for unwatched channels and
  /// for this participant are skipped).
  std::vector<Missing> MissingFor(std::int64_t step, const Manifest& manifest) const;

  /// Removes and returns the messages of `step`, and forgets every older step.
  Inputs Take(std::int64_t step);

 private:
  using Key = std::tuple<std::int32_t, std::string, std::int32_t>;  // sender, channel, seq
  std::int32_t self_;
  bool watch_all_ = false;
  std::set<std::string> watched_;
  std::int64_t oldest_wanted_ = 0;
  std::map<std::int64_t, std::map<Key, Message>> by_step_;
};

}  // namespace swarmsim::cosim
