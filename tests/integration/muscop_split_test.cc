// The swarm split-up of thesis §6.3 (Figs. 6.1, 6.6): 13 UAVs take off into a master at
// the centre and 2, 3 or 4 groups 125 m from it, out of each other's radio range
// (150 m); the master fails between waypoints 1 and 2. Each group must finish the
// mission as its own sub-swarm, and the sub-swarms must arrive at each waypoint
// within 0.5 s of each other (the thesis: "below 500 ms").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "muscop_run.h"

namespace swarmsim::testing {
namespace {

class MuscopSplit : public ::testing::TestWithParam<int> {};

TEST_P(MuscopSplit, EachGroupFinishesAsItsOwnSubSwarmAndTheyArriveTogether) {
  const int groups = GetParam();
  const MuscopRun r = RunMuscop("split_13_g" + std::to_string(groups));
  const int per_group = 12 / groups;
  EXPECT_TRUE(r.run["ended_early"].get<bool>());
  EXPECT_EQ(r.run["metrics"]["engine"]["crashes"], 1);  // the master only
  EXPECT_EQ(r.run["metrics"]["engine"]["commands_rejected_not_owner"], 0);
  // The take-off put UAV 0 in the centre slot: it is the master until it fails.
  for (const auto& e : Events(r.out, "muscop_start")) EXPECT_EQ(e["master"], 0) << e;
  const nlohmann::json& subs = r.metrics["sub_swarms"];
  ASSERT_EQ(subs.size(), static_cast<std::size_t>(groups)) << subs;
  std::map<int, int> sub_of;  // uav -> its final master
  for (const auto& s : subs) {
    EXPECT_EQ(s["uavs"].size(), static_cast<std::size_t>(per_group)) << s;
    for (const auto& u : s["uavs"]) sub_of[u.get<int>()] = s["master"].get<int>();
  }
  EXPECT_EQ(sub_of.size(), 12u);
  EXPECT_EQ(sub_of.count(0), 0u);
  EXPECT_EQ(r.metrics["uavs_landed"], 12);
  EXPECT_EQ(r.metrics["master_changes"], 12);  // every survivor once, at waypoint 2
  // Each survivor drops the other groups at waypoint 1 and the master at waypoint 2.
  std::map<int, int> drops_at;
  for (const auto& e : Events(r.out, "muscop_uav_dropped")) ++drops_at[e["waypoint"].get<int>()];
  EXPECT_EQ(drops_at[1], 12 * (12 - per_group));
  EXPECT_EQ(drops_at[2], 12);
  EXPECT_EQ(drops_at.size(), 2u);
  for (const auto& e : Events(r.out, "muscop_master_change")) EXPECT_EQ(e["waypoint"], 2) << e;
  // Arrival of each sub-swarm at each waypoint (its first UAV there); the spread < 0.5 s.
  std::map<int, std::map<int, double>> arrival_s;  // waypoint -> final master -> t
  for (const auto& e : Events(r.out, "muscop_waypoint_reached")) {
    const int uav = e["uav"].get<int>();
    if (!sub_of.contains(uav)) continue;
    auto [it, fresh] =
        arrival_s[e["waypoint"].get<int>()].emplace(sub_of[uav], e["t_s"].get<double>());
    if (!fresh) it->second = std::min(it->second, e["t_s"].get<double>());
  }
  ASSERT_EQ(arrival_s.size(), 4u);
  for (const auto& [wp, by_sub] : arrival_s) {
    ASSERT_EQ(by_sub.size(), static_cast<std::size_t>(groups)) << "waypoint " << wp;
    double first = 1e18, last = -1e18;
    for (const auto& [sub, t] : by_sub) {
      first = std::min(first, t);
      last = std::max(last, t);
    }
    std::printf("split into %d: waypoint %d, sub-swarm arrivals spread %.3f s\n", groups, wp,
                last - first);
    EXPECT_LT(last - first, 0.5) << "waypoint " << wp;
  }
}

INSTANTIATE_TEST_SUITE_P(Thesis, MuscopSplit, ::testing::Values(2, 3, 4),
                         [](const ::testing::TestParamInfo<int>& test) {
                           return std::to_string(test.param) + "Groups";
                         });

TEST(MuscopSplit, RepeatedSplitRunsAreBitIdentical) {
  ExpectBitIdentical(RunMuscop("split_13_g3", "_rep_a"), RunMuscop("split_13_g3", "_rep_b"));
}

}  // namespace
}  // namespace swarmsim::testing
