// The last position a MUSCOP agent knows of each UAV of its swarm. Every agent
// keeps one entry per UAV, so the swarm holds count squared of them: an entry is
// the 12 bytes of the float position the radio messages carry, and a position
// that a float cannot hold exactly (the agent's own estimate) is kept aside whole.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::muscop {

/// Positions by UAV id in [0, size()), each known or not.
class PositionBook {
 public:
  /// No position known of ids in [0, `count`).
  explicit PositionBook(std::size_t count) : known_(count, false), at_m_(count) {}

  /// Records `position_m` (ENU [m]) for `uav` (an id in [0, size())).
  void Set(std::int32_t uav, const Vec3& position_m) {
    const auto i = static_cast<std::size_t>(uav);
    if (!known_[i]) ++known_count_;
    known_[i] = true;
    at_m_[i] = position_m.cast<float>();
    if (at_m_[i].cast<double>() == position_m) {
      exact_m_.erase(uav);
    } else {
      exact_m_[uav] = position_m;
    }
  }

  /// The last position recorded for `uav` (an id in [0, size())), or none.
  std::optional<Vec3> Get(std::int32_t uav) const {
    const auto i = static_cast<std::size_t>(uav);
    if (!known_[i]) return std::nullopt;
    if (const auto it = exact_m_.find(uav); it != exact_m_.end()) return it->second;
    return at_m_[i].cast<double>();
  }

  /// Ids the book holds: [0, size()).
  std::size_t size() const { return known_.size(); }
  /// How many UAVs have a position.
  int known_count() const { return known_count_; }

 private:
  std::vector<bool> known_;               // by UAV id
  std::vector<Eigen::Vector3f> at_m_;     // by UAV id, ENU [m]
  std::map<std::int32_t, Vec3> exact_m_;  // the positions a float does not hold exactly
  int known_count_ = 0;
};

}  // namespace swarmsim::muscop
