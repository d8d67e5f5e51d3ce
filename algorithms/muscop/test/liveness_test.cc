// Algorithm 6.1: silent UAVs are dropped after TimeToLive, the master passes down the list.
#include "swarmsim/muscop/liveness.h"

#include <gtest/gtest.h>

namespace swarmsim::muscop {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

TEST(Liveness, DropsOnlyUavsSilentLongerThanTimeToLive) {
  Liveness live(2, {1, 2, 0, 3}, 0);
  live.Heard(1, 1 * kS);
  live.Heard(0, 3 * kS);
  EXPECT_TRUE(live.Prune(5 * kS, 5 * kS).empty());  // exactly TTL silent (UAV 3) is not yet dead
  const auto dropped = live.Prune(6 * kS + 1, 5 * kS);
  EXPECT_EQ(dropped, (std::vector<std::int32_t>{1, 3}));
  EXPECT_EQ(live.Master(), 2);  // the master (1) dropped: the next candidate, self, takes over
  EXPECT_EQ(live.Alive(), (std::vector<std::int32_t>{2, 0}));
}

TEST(Liveness, ADroppedUavDoesNotComeBack) {
  Liveness live(0, {1, 0}, 0);
  EXPECT_EQ(live.Prune(6 * kS, 5 * kS).size(), 1u);
  live.Heard(1, 7 * kS);
  EXPECT_FALSE(live.IsAlive(1));
  EXPECT_EQ(live.Master(), 0);
}

TEST(Liveness, SelfMustBeACandidate) { EXPECT_THROW(Liveness(5, {1, 2}, 0), std::invalid_argument); }

}  // namespace
}  // namespace swarmsim::muscop
