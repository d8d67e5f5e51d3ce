// The resilience mechanism of MUSCOP (thesis §6.2, Algorithm 6.1): every UAV keeps
// the time it last heard each other UAV and the master-candidate list; at a
// waypoint it drops the UAVs silent longer than TimeToLive, and the first UAV
// left in the candidate order is the master. Each UAV runs its own copy, so a
// partitioned swarm becomes independent sub-swarms.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace swarmsim::muscop {

/// One UAV's view of who is alive.
class Liveness {
 public:
  /// `self` is the owning UAV; `candidates` every UAV of the swarm, master first (§6.2
  /// order, self included); every other UAV counts as heard at `t_start_ns`.
  Liveness(std::int32_t self, std::vector<std::int32_t> candidates, std::int64_t t_start_ns);

  /// Records a message from `uav` at `t_ns` (Algorithm 6.1, line 13). A UAV already
  /// dropped stays dropped (the thesis has no re-entry).
  void Heard(std::int32_t uav, std::int64_t t_ns);

  /// Drops every UAV silent for more than `ttl_ns` at `t_ns` (lines 18–24); returns
  /// the dropped ids in candidate order (empty if none).
  std::vector<std::int32_t> Prune(std::int64_t t_ns, std::int64_t ttl_ns);

  /// The current master: the first candidate still alive (lines 25–27).
  std::int32_t Master() const { return candidates_.front(); }

  /// UAVs still alive in candidate order, self included.
  const std::vector<std::int32_t>& Alive() const { return candidates_; }

  /// True if `uav` is still in the list.
  bool IsAlive(std::int32_t uav) const;

 private:
  std::int32_t self_;
  std::vector<std::int32_t> candidates_;
  static constexpr std::int64_t kNotTracked = std::numeric_limits<std::int64_t>::min();
  std::vector<std::int64_t>
      last_heard_ns_;  // by UAV id; kNotTracked for self, dropped and non-candidates
};

}  // namespace swarmsim::muscop
