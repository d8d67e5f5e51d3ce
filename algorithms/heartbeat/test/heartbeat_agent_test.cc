// The heartbeat agents in the test bed (engine, channel and agents in one process):
// every UAV hears every other UAV within radio range and none beyond it, and the
// module's counts are the channel's.
#include "swarmsim/heartbeat/heartbeat_agent.h"

#include <gtest/gtest.h>

#include "swarmsim/agent/test_bed.h"
#include "swarmsim/heartbeat/descriptor.h"
#include "swarmsim/heartbeat/host.h"

namespace swarmsim::heartbeat {
namespace {

// Four UAVs 10 m apart and a fifth 3 km away, far beyond the ~110 m range of dcf_80211.
constexpr const char* kScenario = R"(
seed: 5
duration_s: 60
uavs:
  count: 5
  positions_m: [[0, 0, 0], [10, 0, 0], [0, 10, 0], [10, 10, 0], [3000, 0, 0]]
radio: {model: dcf_80211}
modules:
  - module: heartbeat
    params: {takeoff_altitude_m: 15, period_ms: 200, hover_s: 10}
)";

TEST(HeartbeatAgent, EveryoneInRangeHearsEveryoneAndTheCountsAreTheChannels) {
  const agent::TestBed bed({{&Descriptor(), MakeHost}});
  const agent::TestBedRun run = bed.Run(kScenario);
  EXPECT_TRUE(run.result.ended_early);  // every UAV landed before 60 s
  const nlohmann::json& m = run.Metrics("heartbeat");
  ASSERT_EQ(m["agents"].size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m["agents"][i]["peers_heard"], 3) << "UAV " << i;
  EXPECT_EQ(m["agents"][4]["peers_heard"], 0);
  EXPECT_EQ(m["agents"][4]["received"], 0);
  // 10 s at 200 ms: 50 heartbeats each.
  for (const auto& a : m["agents"]) EXPECT_EQ(a["sent"], 50);
  // Swarm totals are counts: JSON integers in run.json, not 250.0.
  EXPECT_TRUE(m["heartbeats_sent"].is_number_integer()) << m["heartbeats_sent"].dump();
  EXPECT_TRUE(m["heartbeats_received"].is_number_integer()) << m["heartbeats_received"].dump();
  EXPECT_EQ(m["heartbeats_sent"].dump(), "250");
  // Every reception the channel delivered is a heartbeat an agent counted.
  EXPECT_EQ(m["heartbeats_received"].get<double>(),
            run.Metrics("netsim")["receptions"].get<double>());
  EXPECT_GT(m["heartbeats_received"].get<double>(), 0.9 * 4 * 3 * 50);
  EXPECT_EQ(run.Events("heartbeat_start").size(), 5u);
  EXPECT_EQ(run.Events("land_sent").size(), 5u);
  EXPECT_EQ(run.Events("touchdown").size(), 5u);
  // Nobody hears the far UAV, so "heard everyone" (4 peers) never happens.
  EXPECT_TRUE(run.Events("heard_everyone").empty());
}

TEST(HeartbeatAgent, HeardEveryoneOnceTheWholeSwarmIsInRange) {
  const agent::TestBed bed({{&Descriptor(), MakeHost}});
  const agent::TestBedRun run = bed.Run(R"(
seed: 5
duration_s: 60
uavs: {count: 4, layout: grid, spacing_m: 10}
modules:
  - module: heartbeat
    params: {takeoff_altitude_m: 15, hover_s: 5}
)");
  const auto heard = run.Events("heard_everyone");
  ASSERT_EQ(heard.size(), 4u);
  for (const agent::LoggedEvent* e : heard) EXPECT_EQ(e->detail["peers"], 3);
  // Each within one broadcast period of the last UAV starting to beat.
  TimeNs last_start = 0;
  for (const agent::LoggedEvent* e : run.Events("heartbeat_start"))
    last_start = std::max(last_start, e->t_ns);
  for (const agent::LoggedEvent* e : heard) EXPECT_LE(e->t_ns, last_start + 300 * kNsPerMs);
}

}  // namespace
}  // namespace swarmsim::heartbeat
