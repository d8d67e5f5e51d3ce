#include "swarmsim/cosim/cpu_placement.h"

#include <sched.h>

#include <algorithm>
#include <numeric>

namespace swarmsim::cosim {

std::vector<int> AllowedCpus() {
  std::vector<int> cpus;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &set)) cpus.push_back(cpu);
  }
  return cpus;
}

bool PinToCpu(pid_t pid, int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (cpu >= 0) {
    CPU_SET(cpu, &set);
  } else {
    for (int allowed : AllowedCpus()) CPU_SET(allowed, &set);
  }
  return ::sched_setaffinity(pid, sizeof set, &set) == 0;
}

std::vector<int> BalancedPlacement(const std::vector<std::int64_t>& work_ns,
                                   const std::vector<int>& cpus) {
  std::vector<int> placement(work_ns.size() + 1, -1);
  if (cpus.empty()) return placement;
  std::vector<std::size_t> order(work_ns.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return work_ns[a] > work_ns[b]; });
  std::vector<std::int64_t> load(cpus.size(), 0);
  std::vector<int> count(cpus.size(), 0);
  for (std::size_t j : order) {
    const auto least =
        static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    placement[1 + j] = cpus[least];
    load[least] += work_ns[j];
    ++count[least];
  }
  std::size_t crowded = 0;
  for (std::size_t c = 1; c < cpus.size(); ++c) {
    if (count[c] > count[crowded] || (count[c] == count[crowded] && load[c] < load[crowded])) {
      crowded = c;
    }
  }
  placement[0] = cpus[crowded];
  return placement;
}

std::int64_t Makespan(const std::vector<std::int64_t>& work_ns, const std::vector<int>& placement) {
  std::vector<std::pair<int, std::int64_t>> per_cpu;
  for (std::size_t j = 0; j < work_ns.size() && 1 + j < placement.size(); ++j) {
    const int cpu = placement[1 + j];
    auto it =
        std::find_if(per_cpu.begin(), per_cpu.end(), [&](const auto& c) { return c.first == cpu; });
    if (it == per_cpu.end()) {
      per_cpu.emplace_back(cpu, work_ns[j]);
    } else {
      it->second += work_ns[j];
    }
  }
  std::int64_t most = 0;
  for (const auto& [cpu, work] : per_cpu) most = std::max(most, work);
  return most;
}

LoadPlacement::LoadPlacement(std::vector<Process> participants, std::vector<int> cpus)
    : participants_(std::move(participants)),
      cpus_(std::move(cpus)),
      placement_(participants_.size() + 1, -1),
      last_work_ns_(participants_.size(), 0) {}

bool LoadPlacement::Update(const std::map<std::int32_t, std::int64_t>& busy_ns,
                           std::int64_t steps) {
  if (participants_.empty() || steps <= last_steps_ || cpus_.size() < 2) return false;
  std::vector<std::int64_t> total(participants_.size(), 0);
  for (std::size_t j = 0; j < participants_.size(); ++j) {
    if (auto it = busy_ns.find(participants_[j].id); it != busy_ns.end()) total[j] = it->second;
  }
  if (last_steps_ < 0) {  // the first call: where the counters stand
    last_work_ns_ = total;
    last_steps_ = steps;
    return false;
  }
  std::vector<std::int64_t> per_step(total.size());
  for (std::size_t j = 0; j < per_step.size(); ++j) {
    per_step[j] = (total[j] - last_work_ns_[j]) / (steps - last_steps_);
  }
  last_work_ns_ = std::move(total);
  last_steps_ = steps;
  const bool pinned =
      std::any_of(placement_.begin(), placement_.end(), [](int cpu) { return cpu >= 0; });
  if (*std::max_element(per_step.begin(), per_step.end()) < kMinWorkNs) {
    if (!pinned) return false;
    Apply(std::vector<int>(placement_.size(), -1));
    return true;
  }
  std::vector<int> balanced = BalancedPlacement(per_step, cpus_);
  if (pinned && Makespan(per_step, balanced) * 10 >= Makespan(per_step, placement_) * 9) {
    return false;
  }
  Apply(balanced);
  return true;
}

void LoadPlacement::Apply(const std::vector<int>& placement) {
  for (std::size_t i = 0; i < placement_.size(); ++i) {
    const pid_t pid = i == 0 ? 0 : participants_[i - 1].pid;
    placement_[i] = PinToCpu(pid, placement[i]) ? placement[i] : -1;
  }
}

}  // namespace swarmsim::cosim
