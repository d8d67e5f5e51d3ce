// Scalability of the resilient MUSCOP (thesis §6.3, Fig. 6.5, case c), short: 100 UAVs,
// 10 % of them and the master failing 15 m before each of waypoints 1, 2 and 3
// (scenarios/muscop/scale_100_fail10.yaml). The mission must complete under the
// fourth master with the 70 survivors, each failure costing the 15 m overhead
// (eq. 6.1, about 1.3 s here), and repeat bit for bit.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "muscop_run.h"

namespace swarmsim::testing {
namespace {

TEST(MuscopScale, HundredUavsLosingTenPercentAndTheMasterAtEachWaypointComplete) {
  const MuscopRun a = RunMuscop("scale_100_fail10", "_a");
  const nlohmann::json& m = a.metrics;
  std::printf("100 UAVs, 10 %% failing per waypoint: waits %s s, mission %.3f s, wall %.1f s\n",
              m["wait_s_mean"].dump().c_str(), m["mission_time_s"].get<double>(),
              a.run["wall_time_s"].get<double>());
  EXPECT_TRUE(a.run["ended_early"].get<bool>());
  EXPECT_EQ(m["uavs_landed"], 70);
  EXPECT_EQ(m["uavs_out_of_mission"], 30);
  ASSERT_EQ(m["sub_swarms"].size(), 1u) << m["sub_swarms"];
  EXPECT_EQ(m["sub_swarms"][0]["master"], 55);  // candidates 44, 45, 54 failed in turn
  EXPECT_EQ(m["sub_swarms"][0]["uavs"].size(), 70u);
  EXPECT_EQ(m["master_changes"], 90 + 80 + 70);
  std::map<int, int> drops_at;
  for (const auto& e : Events(a.out, "muscop_uav_dropped")) ++drops_at[e["waypoint"].get<int>()];
  EXPECT_EQ(drops_at, (std::map<int, int>{{1, 900}, {2, 800}, {3, 700}}));
  EXPECT_LT(m["wait_s_mean"][0].get<double>(), 1.0);
  for (int wp = 1; wp <= 3; ++wp) {  // TTL - t, t the flight time of the last 15 m (eq. 6.1)
    EXPECT_GT(m["wait_s_mean"][wp].get<double>(), 0.5) << wp;
    EXPECT_LT(m["wait_s_mean"][wp].get<double>(), 4.5) << wp;
  }
  ExpectBitIdentical(a, RunMuscop("scale_100_fail10", "_b"));
}

}  // namespace
}  // namespace swarmsim::testing
