#include "swarmsim/muscop/liveness.h"

#include <algorithm>
#include <stdexcept>

namespace swarmsim::muscop {

Liveness::Liveness(std::int32_t self, std::vector<std::int32_t> candidates, std::int64_t t_start_ns)
    : self_(self), candidates_(std::move(candidates)) {
  if (std::find(candidates_.begin(), candidates_.end(), self_) == candidates_.end()) {
    throw std::invalid_argument("muscop: UAV " + std::to_string(self_) +
                                " is not in its master-candidate list");
  }
  std::int32_t largest = 0;
  for (std::int32_t uav : candidates_) {
    if (uav < 0)
      throw std::invalid_argument("muscop: negative UAV id " + std::to_string(uav) +
                                  " in the master-candidate list");
    largest = std::max(largest, uav);
  }
  last_heard_ns_.assign(static_cast<std::size_t>(largest) + 1, kNotTracked);
  for (std::int32_t uav : candidates_) {
    if (uav != self_) last_heard_ns_[static_cast<std::size_t>(uav)] = t_start_ns;
  }
}

void Liveness::Heard(std::int32_t uav, std::int64_t t_ns) {
  if (uav < 0 || static_cast<std::size_t>(uav) >= last_heard_ns_.size()) return;
  std::int64_t& last = last_heard_ns_[static_cast<std::size_t>(uav)];
  if (last != kNotTracked) last = std::max(last, t_ns);
}

std::vector<std::int32_t> Liveness::Prune(std::int64_t t_ns, std::int64_t ttl_ns) {
  std::vector<std::int32_t> dropped;
  for (std::int32_t uav : candidates_) {
    if (uav == self_) continue;
    if (t_ns - last_heard_ns_[static_cast<std::size_t>(uav)] > ttl_ns) dropped.push_back(uav);
  }
  for (std::int32_t uav : dropped) {
    last_heard_ns_[static_cast<std::size_t>(uav)] = kNotTracked;
    candidates_.erase(std::find(candidates_.begin(), candidates_.end(), uav));
  }
  return dropped;
}

bool Liveness::IsAlive(std::int32_t uav) const {
  return std::find(candidates_.begin(), candidates_.end(), uav) != candidates_.end();
}

}  // namespace swarmsim::muscop
