// The files a run writes from what the coordinator observes: events.jsonl,
// trajectories.csv and lcm.log, fed with synthetic bus messages.
#include "swarmsim/cli/run_outputs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <sstream>

#include "scratch_dir.h"
#include "swarmsim/cosim/inbox.h"
#include "swarmsim/interface/channels.h"
#include "swarmsim/metrics_t.hpp"
#include "swarmsim/sim_event_batch_t.hpp"
#include "swarmsim/swarm_state_t.hpp"

namespace swarmsim::cli {
namespace {

namespace fs = std::filesystem;

constexpr TimeNs kStepNs = 10'000'000;

template <class T>
cosim::Message Encode(std::string_view channel, const T& value) {
  cosim::Message m;
  m.channel = std::string(channel);
  m.header = value.header;
  m.bytes.resize(static_cast<std::size_t>(value.getEncodedSize()));
  value.encode(m.bytes.data(), 0, static_cast<int>(m.bytes.size()));
  return m;
}

cosim_header_t Header(TimeNs t_ns, std::int32_t sender, std::int64_t step) {
  cosim_header_t h;
  h.t_ns = t_ns;
  h.sender = sender;
  h.step = step;
  h.seq = 0;
  return h;
}

// An EVENTS batch from `source` (participant `sender`) published in `step`.
cosim::Message Events(const std::string& source, std::int32_t sender, std::int64_t step,
                      std::vector<std::pair<TimeNs, std::string>> events) {
  sim_event_batch_t batch;
  batch.header = Header(events.front().first, sender, step);
  batch.source = source;
  for (const auto& [t_ns, kind] : events) {
    sim_event_t e;
    e.t_ns = t_ns;
    e.uav = 0;
    e.kind = kind;
    e.detail = R"({"speed_mps":1.5})";
    batch.events.push_back(e);
  }
  batch.n_events = static_cast<std::int32_t>(batch.events.size());
  return Encode(channels::kEvents, batch);
}

// The state of two UAVs at the end of `step`.
cosim::Message State(std::int64_t step) {
  swarm_state_t state;
  state.header = Header((step + 1) * kStepNs, 1, step);
  for (int id = 0; id < 2; ++id) {
    uav_state_t u{};
    u.id = id;
    u.truth.position_m[0] = id + 0.5;
    u.truth.attitude_wxyz[0] = 1;
    u.estimate.position_m[0] = id + 0.25;
    u.mode = uav_state_t::MODE_HOLD;
    u.battery_soc = 0.75;
    u.energy_used_wh = 0.125;
    state.uavs.push_back(u);
  }
  state.n_uavs = 2;
  return Encode(channels::kSwarmState, state);
}

cosim::Window WindowOf(std::int64_t step) {
  return {step, step * kStepNs, (step + 1) * kStepNs, false};
}

class RunOutputsTest : public ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    files_.dir = dir_.string();
    files_.events = (dir_ / "events.jsonl").string();
    files_.trajectories = (dir_ / "trajectories.csv").string();
  }

  // Feeds `messages` as the observed inputs of `step`.
  static void Step(RunOutputs& outputs, std::int64_t step, std::vector<cosim::Message> messages) {
    cosim::Inbox inbox(0);
    inbox.WatchAll();
    for (cosim::Message& m : messages) {
      m.header.step = step;
      inbox.Add(std::move(m));
    }
    outputs.OnStep(WindowOf(step), inbox.Take(step));
  }

  static std::string Read(const std::string& path) {
    std::stringstream text;
    text << std::ifstream(path).rdbuf();
    return text.str();
  }

  OutputFiles files_;
};

TEST_F(RunOutputsTest, EventsAreWrittenInTimeOrderOnceNoEarlierOneCanCome) {
  OutputsParams params;
  params.trajectory_rate_hz = 0;
  RunOutputs outputs(files_, params, kStepNs);
  // Step 3: the engine reports an event at 35 ms, netsim (a window behind) one at 25 ms.
  Step(outputs, 3,
       {Events("engine", 1, 3, {{35'000'000, "touchdown"}}),
        Events("netsim", 2, 3, {{25'000'000, "radio_off"}, {25'000'000, "radio_on"}})});
  // Only what is older than one window before step 3 (20 ms) is final: nothing yet.
  EXPECT_EQ(outputs.events_written(), 0);
  // Step 4 (40..50 ms): an event at 30 ms can still come from netsim; 25 ms is final.
  Step(outputs, 4, {Events("netsim", 2, 4, {{30'000'000, "collision"}})});
  EXPECT_EQ(outputs.events_written(), 2);
  outputs.Finish();
  EXPECT_EQ(outputs.events_written(), 4);
  EXPECT_EQ(
      Read(files_.events),
      R"({"t_s":0.025,"t_ns":25000000,"source":"netsim","uav":0,"kind":"radio_off","speed_mps":1.5})"
      "\n"
      R"({"t_s":0.025,"t_ns":25000000,"source":"netsim","uav":0,"kind":"radio_on","speed_mps":1.5})"
      "\n"
      R"({"t_s":0.03,"t_ns":30000000,"source":"netsim","uav":0,"kind":"collision","speed_mps":1.5})"
      "\n"
      R"({"t_s":0.035,"t_ns":35000000,"source":"engine","uav":0,"kind":"touchdown","speed_mps":1.5})"
      "\n");
  const std::string trajectories = Read(files_.trajectories);
  EXPECT_EQ(trajectories.find('\n') + 1, trajectories.size());  // the header only
}

TEST_F(RunOutputsTest, ExcludedEventKindsAreNotWritten) {
  OutputsParams params;
  params.trajectory_rate_hz = 0;
  params.exclude_events = "command_accepted, command_completed";
  RunOutputs outputs(files_, params, kStepNs);
  Step(outputs, 1,
       {Events("engine", 1, 1,
               {{10'000'000, "command_accepted"}, {12'000'000, "touchdown"},
                {15'000'000, "command_completed"}})});
  outputs.Finish();
  EXPECT_EQ(outputs.events_written(), 1);
  EXPECT_EQ(
      Read(files_.events),
      R"({"t_s":0.012,"t_ns":12000000,"source":"engine","uav":0,"kind":"touchdown","speed_mps":1.5})"
      "\n");
}

TEST(EventKinds, ACommaListWithSpacesGivesItsWords) {
  EXPECT_EQ(EventKinds(" command_accepted,command_completed , x "),
            (std::set<std::string>{"command_accepted", "command_completed", "x"}));
  EXPECT_TRUE(EventKinds("").empty());
  EXPECT_TRUE(EventKinds(" , ").empty());
}

TEST_F(RunOutputsTest, EventsAtOneTimeAreOrderedBySender) {
  RunOutputs outputs(files_, OutputsParams{}, kStepNs);
  Step(outputs, 0,
       {Events("netsim", 2, 0, {{5'000'000, "b"}}), Events("engine", 1, 0, {{5'000'000, "a"}})});
  outputs.Finish();
  const std::string text = Read(files_.events);
  EXPECT_LT(text.find(R"("kind":"a")"), text.find(R"("kind":"b")")) << text;
}

TEST_F(RunOutputsTest, TrajectoriesAreSampledAtTheirRate) {
  OutputsParams params;
  params.trajectory_rate_hz = 50;  // one row per UAV every 20 ms = every second step
  RunOutputs outputs(files_, params, kStepNs);
  for (std::int64_t step = 0; step < 5; ++step) Step(outputs, step, {State(step)});
  outputs.Finish();
  std::istringstream rows(Read(files_.trajectories));
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line,
            "t_s,uav,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,est_x_m,est_y_m,est_z_m,"
            "est_vx_mps,est_vy_mps,est_vz_mps,mode,battery_soc,energy_wh");
  std::vector<std::string> got;
  while (std::getline(rows, line)) got.push_back(line);
  // States at 10, 20, 30, 40, 50 ms: sampled at 10 (the first), 20 and 40 ms.
  ASSERT_EQ(got.size(), 6u);
  EXPECT_EQ(got[0],
            "0.010,0,0.5000,0.0000,0.0000,0.0000,0.0000,0.0000,1.000000,0.000000,0.000000,"
            "0.000000,0.2500,0.0000,0.0000,0.0000,0.0000,0.0000,3,0.750000,0.125000");
  EXPECT_EQ(got[1].substr(0, 12), "0.010,1,1.50");
  EXPECT_EQ(got[2].substr(0, 8), "0.020,0,");
  EXPECT_EQ(got[4].substr(0, 8), "0.040,0,");
}

TEST_F(RunOutputsTest, NoTrajectoriesAtRateZero) {
  OutputsParams params;
  params.trajectory_rate_hz = 0;
  RunOutputs outputs(files_, params, kStepNs);
  Step(outputs, 0, {State(0)});
  outputs.Finish();
  const std::string text = Read(files_.trajectories);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
}

TEST_F(RunOutputsTest, MetricsAreKeptByParticipant) {
  RunOutputs outputs(files_, OutputsParams{}, kStepNs);
  metrics_t m;
  m.header = Header(kStepNs, 3, 0);
  m.name = "heartbeat";
  m.json = R"({"delivery_ratio":1})";
  Step(outputs, 0, {Encode(channels::kMetrics, m)});
  EXPECT_EQ(outputs.metrics(),
            (std::map<std::string, std::string>{{"heartbeat", R"({"delivery_ratio":1})"}}));
}

TEST_F(RunOutputsTest, TheLcmLogHoldsEveryMessageWithoutTheRunId) {
  files_.lcm_log = (dir_ / "lcm.log").string();
  RunOutputs outputs(files_, OutputsParams{}, kStepNs);
  Step(outputs, 0, {State(0), Events("engine", 1, 0, {{5'000'000, "a"}})});
  outputs.Finish();
  lcm::LogFile log(files_.lcm_log, "r");
  std::vector<std::pair<std::string, std::int64_t>> seen;
  while (const lcm::LogEvent* e = log.readNextEvent()) seen.emplace_back(e->channel, e->timestamp);
  // Channels in name order, timestamps the messages' sim time [us].
  EXPECT_EQ(seen, (std::vector<std::pair<std::string, std::int64_t>>{
                      {"SWARMSIM/EVENTS", 5'000}, {"SWARMSIM/SWARM_STATE", 10'000}}));
}

}  // namespace
}  // namespace swarmsim::cli
