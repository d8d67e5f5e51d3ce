// A set of UAV ids of one swarm, one bit per UAV: what a MUSCOP agent collects
// from every other UAV (acknowledgements) costs it count / 8 bytes, not a tree
// node per UAV.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swarmsim::muscop {

/// Ids in [0, capacity), each in or out.
class UavSet {
 public:
  /// An empty set of ids in [0, `capacity`).
  explicit UavSet(std::size_t capacity) : in_(capacity, false) {}

  /// Adds `uav` (an id in [0, capacity)); adding it again changes nothing.
  void insert(std::int32_t uav) {
    auto bit = in_[static_cast<std::size_t>(uav)];
    if (!bit) {
      bit = true;
      ++size_;
    }
  }

  /// How many ids are in.
  std::size_t size() const { return size_; }

 private:
  std::vector<bool> in_;  // by UAV id
  std::size_t size_ = 0;
};

}  // namespace swarmsim::muscop
