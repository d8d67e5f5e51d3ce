// A whole run through real processes: its outputs, their determinism, and
// their independence from bus loss and from other runs on the same host.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_helpers.h"

namespace swarmsim::testing {
namespace {

const char* kOutputs[] = {"events.jsonl", "trajectories.csv", "radio.csv", "lcm.log"};

std::string RunSmall(const std::string& name, const std::string& extra = "") {
  std::string out = FreshDir(name);
  CommandResult r = Swarmsim("run " + TestScenario("heartbeat_small.yaml") + " --quiet --out " + out + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

TEST(Run, SmallScenarioWritesEveryOutput) {
  std::string out = RunSmall("small");
  nlohmann::json run = nlohmann::json::parse(ReadFile(out + "/run.json"));
  EXPECT_EQ(run["status"], "completed");
  EXPECT_EQ(run["seed"], 7);
  EXPECT_EQ(run["uav_count"], 10);
  EXPECT_GT(run["real_time_factor"].get<double>(), 1.0);
  EXPECT_TRUE(run["ended_early"].get<bool>());  // every UAV landed before 90 s
  // Climb to 10 m at 2.5 m/s, 20 s of heartbeats, land (slow final descent below 10 m).
  EXPECT_GT(run["sim_time_s"].get<double>(), 40.0);
  EXPECT_LT(run["sim_time_s"].get<double>(), 75.0);
  EXPECT_EQ(run["participants"].size(), 3u);
  const auto& hb = run["metrics"]["heartbeat"];
  EXPECT_EQ(hb["agents"].size(), 10u);
  for (const auto& agent : hb["agents"]) {
    EXPECT_EQ(agent["peers_heard"], 9);
    // Reception end minus enqueue: the 160 us airtime of 64 B (+36 B MAC) at 6 Mb/s, plus
    // an occasional deferral.
    EXPECT_GT(agent["mean_latency_ms"].get<double>(), 0.160);
    EXPECT_LT(agent["mean_latency_ms"].get<double>(), 0.2);
  }
  EXPECT_GT(hb["delivery_ratio"].get<double>(), 0.98);
  EXPECT_GT(run["metrics"]["events"].get<int>(), 40);
  // The resolved scenario holds every default and validates again.
  CommandResult again = Swarmsim("validate " + out + "/scenario.resolved.yaml");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  // Every event line is a JSON object with time, source and kind, in time order.
  std::istringstream events(ReadFile(out + "/events.jsonl"));
  double last_t = -1;
  int takeoffs = 0, landings = 0;
  for (std::string line; std::getline(events, line);) {
    nlohmann::json e = nlohmann::json::parse(line);
    EXPECT_GE(e["t_s"].get<double>(), last_t);
    last_t = e["t_s"].get<double>();
    takeoffs += e["kind"] == "command_completed" && e["command"] == "takeoff";
    landings += e["kind"] == "touchdown";
  }
  EXPECT_EQ(takeoffs, 10);
  EXPECT_EQ(landings, 10);
  EXPECT_EQ(run["metrics"]["engine"]["crashes"], 0);
  EXPECT_EQ(run["metrics"]["netsim"]["model"], "dcf_80211");
  // trajectories.csv: a header, then 10 Hz x 10 UAVs.
  std::istringstream rows(ReadFile(out + "/trajectories.csv"));
  std::string header;
  std::getline(rows, header);
  EXPECT_EQ(header.rfind("t_s,uav,x_m,y_m,z_m,", 0), 0u);
  int count = 0;
  for (std::string line; std::getline(rows, line);) ++count;
  EXPECT_NEAR(count, run["sim_time_s"].get<double>() * 10 * 10, 20);
  // radio.csv: 10 node rows and 90 directed links.
  std::istringstream links(ReadFile(out + "/radio.csv"));
  int node_rows = 0, link_rows = 0;
  for (std::string line; std::getline(links, line);) {
    node_rows += line.rfind("node,", 0) == 0;
    link_rows += line.rfind("link,", 0) == 0;
  }
  EXPECT_EQ(node_rows, 10);
  EXPECT_EQ(link_rows, 90);
  EXPECT_GT(ReadFile(out + "/lcm.log").size(), 10000u);
}

TEST(Run, SameScenarioAndSeedGiveIdenticalOutputs) {
  std::string a = RunSmall("determinism_a");
  std::string b = RunSmall("determinism_b");
  for (const char* file : kOutputs) {
    EXPECT_EQ(ReadFile(a + "/" + file), ReadFile(b + "/" + file)) << file << " differs";
  }
}

TEST(Run, AnotherSeedIsAnotherRun) {
  std::string a = RunSmall("seed_a");
  std::string b = RunSmall("seed_b", "--seed 8");
  nlohmann::json run = nlohmann::json::parse(ReadFile(b + "/run.json"));
  EXPECT_EQ(run["seed"], 8);
  EXPECT_NE(ReadFile(a + "/scenario.resolved.yaml"), ReadFile(b + "/scenario.resolved.yaml"));
}

TEST(Run, LossOnTheBusLeavesOutputsBitIdentical) {
  std::string clean = RunSmall("lossless");
  std::string lossy_shm = RunSmall("lossy_shm", "--bus-loss 0.05 --transport shm");
  std::string lossy_lcm = RunSmall("lossy_lcm", "--bus-loss 0.05 --transport lcm");
  for (const char* file : kOutputs) {
    EXPECT_EQ(ReadFile(clean + "/" + file), ReadFile(lossy_shm + "/" + file)) << file << " differs (shm)";
    EXPECT_EQ(ReadFile(clean + "/" + file), ReadFile(lossy_lcm + "/" + file)) << file << " differs (lcm)";
  }
}

// The largest message in LCM log `path` [bytes].
std::size_t LargestLoggedMessage(const std::string& path) {
  const std::string log = ReadFile(path);
  const auto word = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = v << 8 | static_cast<std::uint8_t>(log[at + i]);
    return v;
  };
  std::size_t largest = 0;
  for (std::size_t at = 0; at + 28 <= log.size();) {  // sync, number, time, lengths
    const std::uint32_t channel_bytes = word(at + 20), data_bytes = word(at + 24);
    largest = std::max<std::size_t>(largest, data_bytes);
    at += 28 + channel_bytes + data_bytes;
  }
  return largest;
}

// On a 64 KiB ring every message over 16 KiB goes through a side segment, with
// 5 % of the messages lost on the way: the outputs are those of the default bus.
TEST(Run, MessagesLargerThanTheRingLeaveOutputsBitIdentical) {
  const std::string scenario = TestScenario("heartbeat_100_ideal.yaml");
  const std::string plain = FreshDir("big_plain"), small = FreshDir("big_small_ring");
  CommandResult a = Swarmsim("run " + scenario + " --quiet --out " + plain);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  CommandResult b = Swarmsim("run " + scenario + " --quiet --bus-ring-bytes 65536 --bus-loss 0.05 --out " + small);
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_GT(LargestLoggedMessage(plain + "/lcm.log"), 65536u / 4);
  for (const char* file : kOutputs) {
    EXPECT_EQ(ReadFile(plain + "/" + file), ReadFile(small + "/" + file)) << file << " differs";
  }
  const std::string run_id = nlohmann::json::parse(ReadFile(small + "/run.json"))["run_id"];
  EXPECT_FALSE(std::filesystem::exists("/dev/shm/swarmsim-" + run_id + ".0"));  // removed
}

// 100 UAVs over dcf_80211 with shadowing and fading: every sender's receivers
// and every frame's draws are split over the channel's threads.
TEST(Run, NetsimThreadsLeaveOutputsBitIdentical) {
  const std::string scenario = TestScenario("heartbeat_100_ideal.yaml");
  const std::string radio =
      " --set duration_s=6 --set radio.model=dcf_80211 --set radio.propagation.shadowing_sigma_db=4"
      " --set radio.propagation.nakagami=true --set radio.threads=";
  const std::string one = FreshDir("threads_1"), two = FreshDir("threads_2");
  CommandResult a = Swarmsim("run " + scenario + " --quiet --out " + one + radio + "1");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  CommandResult b = Swarmsim("run " + scenario + " --quiet --out " + two + radio + "2");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_GT(ReadFile(one + "/radio.csv").size(), 100000u);  // 100 x 99 links heard
  for (const char* file : kOutputs) {
    EXPECT_EQ(ReadFile(one + "/" + file), ReadFile(two + "/" + file)) << file << " differs";
  }
}

TEST(Run, SharedMemoryAndLcmGiveIdenticalOutputs) {
  std::string shm = RunSmall("on_shm", "--transport shm");
  std::string lcm = RunSmall("on_lcm", "--transport lcm");
  for (const char* file : kOutputs) {
    EXPECT_EQ(ReadFile(shm + "/" + file), ReadFile(lcm + "/" + file)) << file << " differs";
  }
  nlohmann::json run_shm = nlohmann::json::parse(ReadFile(shm + "/run.json"));
  nlohmann::json run_lcm = nlohmann::json::parse(ReadFile(lcm + "/run.json"));
  EXPECT_EQ(run_shm["bus"], "shm://swarmsim-" + run_shm["run_id"].get<std::string>());
  EXPECT_TRUE(run_lcm["bus"].get<std::string>().starts_with("udpm://239.255.76.67:")) << run_lcm["bus"];
  EXPECT_TRUE(run_lcm["bus"].get<std::string>().ends_with("?ttl=0")) << run_lcm["bus"];
  // The coordinator removed the segment.
  EXPECT_FALSE(std::ifstream("/dev/shm/swarmsim-" + run_shm["run_id"].get<std::string>()).good());
}

// Over LCM with every message over 4 KiB sent in pieces, 5 % of all messages
// (pieces and requests too) lost on the way: the outputs are those of the shared-memory bus.
TEST(Run, MessagesLargerThanTheLcmChunkLeaveOutputsBitIdentical) {
  const std::string scenario = TestScenario("heartbeat_100_ideal.yaml");
  const std::string shm = FreshDir("chunk_shm"), lcm = FreshDir("chunk_lcm");
  CommandResult a = Swarmsim("run " + scenario + " --quiet --transport shm --out " + shm);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  CommandResult b = Swarmsim("run " + scenario +
                             " --quiet --transport lcm --bus-chunk-bytes 4096 --bus-loss 0.05 --out " + lcm);
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_GT(LargestLoggedMessage(shm + "/lcm.log"), 4u * 4096);
  for (const char* file : kOutputs) {
    EXPECT_EQ(ReadFile(shm + "/" + file), ReadFile(lcm + "/" + file)) << file << " differs";
  }
}

TEST(Run, TwoRunsOnOneBusNeverHearEachOther) {
  // Both runs share one namespace and one multicast port; only the run id in the
  // channel names separates them. Each must equal a run made alone.
  std::string alone = RunSmall("alone");
  std::string a = FreshDir("together_a"), b = FreshDir("together_b");
  std::string scenario = TestScenario("heartbeat_small.yaml");
  CommandResult r = Shell("export SWARMSIM_LCM_PORT=7667; $SWARMSIM run " + scenario + " --transport lcm --quiet --out " +
                          a + " & first=$!; $SWARMSIM run " + scenario + " --transport lcm --quiet --out " + b +
                          " && wait $first");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : kOutputs) {
    EXPECT_EQ(ReadFile(alone + "/" + file), ReadFile(a + "/" + file)) << file << " differs (a)";
    EXPECT_EQ(ReadFile(alone + "/" + file), ReadFile(b + "/" + file)) << file << " differs (b)";
  }
  nlohmann::json run_a = nlohmann::json::parse(ReadFile(a + "/run.json"));
  nlohmann::json run_b = nlohmann::json::parse(ReadFile(b + "/run.json"));
  EXPECT_EQ(run_a["bus"], run_b["bus"]);
  EXPECT_NE(run_a["run_id"], run_b["run_id"]);
}

}  // namespace
}  // namespace swarmsim::testing
