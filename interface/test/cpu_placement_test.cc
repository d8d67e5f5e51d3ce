// Placing a run's processes on CPUs by their measured work.
#include "swarmsim/cosim/cpu_placement.h"

#include <gtest/gtest.h>

namespace swarmsim::cosim {
namespace {

// The 100-UAV MUSCOP bench's work per step [ns]: engine, netsim, muscop.
const std::vector<std::int64_t> kMuscopWork{130'000, 250'000, 170'000};

TEST(CpuPlacement, LongestWorkFirstOntoTheLeastLoadedCpu) {
  // netsim alone, engine and muscop together with the coordinator: the
  // placement measured fastest.
  EXPECT_EQ(BalancedPlacement(kMuscopWork, {0, 1}), (std::vector<int>{1, 1, 0, 1}));
  EXPECT_EQ(Makespan(kMuscopWork, {1, 1, 0, 1}), 300'000);
  EXPECT_EQ(Makespan(kMuscopWork, {0, 0, 1, 1}), 420'000);
  // More CPUs than participants: one each, in the order of the CPU list; the
  // coordinator with the least loaded of them.
  EXPECT_EQ(BalancedPlacement(kMuscopWork, {4, 6, 7, 9, 11}), (std::vector<int>{7, 7, 4, 6}));
  EXPECT_EQ(BalancedPlacement(kMuscopWork, {}), (std::vector<int>(4, -1)));
}

TEST(CpuPlacement, PinsOnlyWhenTheStepsHoldWorkAndKeepsAGoodPlacement) {
  const std::vector<int> cpus = AllowedCpus();
  if (cpus.size() < 2) GTEST_SKIP() << "needs two CPUs";
  // Every participant "process" is this one (pid 0): the test sees the
  // decisions, not the effect. Ids 1, 2, 3 as on the bus.
  LoadPlacement placement({{1, 0}, {2, 0}, {3, 0}}, {cpus[0], cpus[1]});
  const auto after = [](std::int64_t steps, const std::vector<std::int64_t>& per_step) {
    std::map<std::int32_t, std::int64_t> busy_ns;
    for (std::size_t j = 0; j < per_step.size(); ++j) {
      busy_ns[static_cast<std::int32_t>(j + 1)] = per_step[j] * steps;
    }
    return busy_ns;
  };
  EXPECT_FALSE(placement.Update(after(100, kMuscopWork), 100));  // first look: a baseline only
  EXPECT_EQ(placement.placement(), (std::vector<int>(4, -1)));
  EXPECT_TRUE(placement.Update(after(200, kMuscopWork), 200));
  EXPECT_EQ(placement.placement(), (std::vector<int>{cpus[1], cpus[1], cpus[0], cpus[1]}));
  EXPECT_FALSE(placement.Update(after(300, kMuscopWork), 300));  // same work: stays
  // Idle participants (the lockstep bench): back to the scheduler.
  std::map<std::int32_t, std::int64_t> total = after(300, kMuscopWork);
  for (auto& [id, w] : total) w += 2'000 * 100;
  EXPECT_TRUE(placement.Update(total, 400));
  EXPECT_EQ(placement.placement(), (std::vector<int>(4, -1)));
  PinToCpu(0, -1);
}

}  // namespace
}  // namespace swarmsim::cosim
