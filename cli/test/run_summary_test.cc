// run.json and the lines a run prints at its end.
#include "swarmsim/cli/run_summary.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "swarmsim/cli/catalogue.h"

namespace swarmsim::cli {
namespace {

namespace fs = std::filesystem;

RunReport Completed() {
  RunReport r;
  r.status = "completed";
  r.scenario_path = "scenarios/quickstart.yaml";
  r.scenario_name = "quickstart";
  r.run_id = "0badcafe";
  r.bus = "shm://swarmsim-0badcafe";
  r.seed = 42;
  r.uav_count = 10;
  r.sim_time_ns = 76'920'000'000;
  r.wall_time_s = 0.64;
  r.steps = 7692;
  r.step_ns = 10'000'000;
  r.ended_early = true;
  r.participants = {{1, "engine", "/bin/swarmsim-engine", 0.25}};
  r.cpus = {{"swarmsim", 1}, {"engine", 0}};
  r.participant_metrics = {{"engine", R"({"crashes":0})"}};
  r.events = 111;
  return r;
}

OutputFiles Files() {
  OutputFiles f;
  f.dir = "runs/quickstart";
  f.logs_dir = "runs/quickstart/logs";
  return f;
}

TEST(RunSummary, RunJsonHoldsTheDocumentedKeysInOrder) {
  const nlohmann::ordered_json j = RunJson(Completed());
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"status", "scenario", "name", "seed", "uav_count",
                                            "sim_time_s", "wall_time_s", "real_time_factor",
                                            "steps", "step_s", "ended_early", "run_id", "bus",
                                            "versions", "participants", "cpus", "metrics"}));
  // Times are exact decimals of the integer nanoseconds.
  EXPECT_EQ(j["sim_time_s"].dump(), "76.92");
  EXPECT_EQ(j["step_s"].dump(), "0.01");
  EXPECT_DOUBLE_EQ(j["real_time_factor"].get<double>(), 76.92 / 0.64);
  EXPECT_EQ(j["participants"].dump(),
            R"([{"id":1,"name":"engine","program":"/bin/swarmsim-engine","busy_s":0.25}])");
  EXPECT_EQ(j["cpus"].dump(), R"({"swarmsim":1,"engine":0})");
  EXPECT_EQ(j["metrics"].dump(), R"({"events":111,"engine":{"crashes":0}})");
  EXPECT_EQ(j["versions"]["interface"].size(), 11u);
  EXPECT_EQ(j["versions"]["interface"]["swarm_state_t"].get<std::string>().size(), 16u);
}

TEST(RunSummary, AFailureNamesWhoAndWhy) {
  RunReport r = Completed();
  r.status = "failed";
  r.failed_participant = "netsim";
  r.failure = "netsim was killed by signal 9 (Killed)";
  r.wall_time_s = 0;
  const nlohmann::ordered_json j = RunJson(r);
  EXPECT_EQ(j["failure"].dump(),
            R"j({"participant":"netsim","reason":"netsim was killed by signal 9 (Killed)"})j");
  EXPECT_EQ(j["real_time_factor"].get<double>(), 0.0);
  EXPECT_FALSE(RunJson(Completed()).contains("failure"));
}

TEST(RunSummary, RunJsonIsWrittenWhole) {
  const fs::path dir = fs::temp_directory_path() / "swarmsim_run_summary_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "run.json").string();
  WriteRunJson(path, Completed());
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  EXPECT_EQ(text.str(), RunJson(Completed()).dump(2) + "\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  fs::remove_all(dir);
}

TEST(RunSummary, ACompletedRunSaysHowFastAndWhere) {
  EXPECT_EQ(CompletionSummary(Completed(), Files()),
            "swarmsim: 10 UAVs, 76.9 s simulated in 0.64 s (120.2x real time), every module done\n"
            "swarmsim: outputs in runs/quickstart/ (run.json, events.jsonl, trajectories.csv, "
            "radio.csv)\n");
  RunReport to_the_end = Completed();
  to_the_end.ended_early = false;
  OutputFiles with_log = Files();
  with_log.lcm_log = "runs/quickstart/lcm.log";
  EXPECT_EQ(CompletionSummary(to_the_end, with_log),
            "swarmsim: 10 UAVs, 76.9 s simulated in 0.64 s (120.2x real time)\n"
            "swarmsim: outputs in runs/quickstart/ (run.json, events.jsonl, trajectories.csv, "
            "radio.csv, lcm.log)\n");
}

TEST(RunSummary, ACompletedRunSaysHowHealthyItsUavsWere) {
  RunReport r = Completed();
  r.participant_metrics["engine"] =
      R"({"uav_collisions":46,"crashes":0,"near_misses":12,"failed_uavs":0,)"
      R"("airborne_uavs":0,"landing_uavs":0})";
  EXPECT_EQ(CompletionSummary(r, Files()),
            "swarmsim: 10 UAVs, 76.9 s simulated in 0.64 s (120.2x real time), every module done\n"
            "swarmsim: health: 46 UAV collisions, 0 crashes, 12 near misses, 0 failed, 0 lost\n"
            "swarmsim: outputs in runs/quickstart/ (run.json, events.jsonl, trajectories.csv, "
            "radio.csv)\n");
  const nlohmann::ordered_json j = RunJson(r);
  EXPECT_EQ(j.back().dump(),
            R"({"uav_collisions":46,"crashes":0,"near_misses":12,"failed_uavs":0,"lost_uavs":0})");
  EXPECT_EQ(j["health"], j.back());  // the last key, after "metrics"
}

TEST(RunSummary, BuildingsOfTheDefaultHeightAreReported) {
  RunReport r = Completed();
  EXPECT_FALSE(RunJson(r).contains("world"));
  r.buildings = 2171;
  r.default_height_buildings = 2161;
  r.default_building_height_m = 9.5;
  EXPECT_EQ(CompletionSummary(r, Files()),
            "swarmsim: 10 UAVs, 76.9 s simulated in 0.64 s (120.2x real time), every module done\n"
            "swarmsim: world: 2161 of 2171 buildings without height or building:levels stood "
            "9.5 m tall (world.default_building_height_m)\n"
            "swarmsim: outputs in runs/quickstart/ (run.json, events.jsonl, trajectories.csv, "
            "radio.csv)\n");
  EXPECT_EQ(RunJson(r)["world"].dump(),
            R"({"buildings":2171,"default_height_buildings":2161,"default_building_height_m":9.5})");
}

TEST(RunSummary, AFailedRunShowsTheCulpritsLastLines) {
  RunReport r = Completed();
  r.status = "failed";
  r.failed_participant = "netsim";
  r.failure = "netsim exited with code 3";
  EXPECT_EQ(FailureSummary(r, Files(), "  | bad radio\n"),
            "swarmsim: run failed: netsim exited with code 3\n"
            "swarmsim: last lines of runs/quickstart/logs/netsim.log:\n"
            "  | bad radio\n"
            "swarmsim: what was written so far is in runs/quickstart\n");
  r.status = "interrupted";
  r.failed_participant = "";
  r.failure = "interrupted by Interrupt";
  EXPECT_EQ(FailureSummary(r, Files(), ""),
            "swarmsim: run interrupted: interrupted by Interrupt\n"
            "swarmsim: what was written so far is in runs/quickstart\n");
}

TEST(RunSummary, TheStartReportComesFromThePlan) {
  const scenario::Scenario s = ScenarioCatalogue().LoadFromString(
      "name: hb\nseed: 5\nuavs: {count: 3}\nmodules:\n  - module: heartbeat\n", "/s/hb.yaml");
  RunOptions options;
  options.scenario_path = "s/hb.yaml";
  const PlanEnvironment environment{"/bin", "0badcafe", nullptr, nullptr};
  const RunReport r = StartReport(PlanRun(s, options, environment), "s/hb.yaml");
  EXPECT_EQ(r.status, "running");
  EXPECT_EQ(r.scenario_path, "s/hb.yaml");
  EXPECT_EQ(r.scenario_name, "hb");
  EXPECT_EQ(r.seed, 5u);
  EXPECT_EQ(r.uav_count, 3);
  EXPECT_EQ(r.run_id, "0badcafe");
  EXPECT_EQ(r.bus, "shm://swarmsim-0badcafe");
  EXPECT_EQ(r.step_ns, 10'000'000);
  ASSERT_EQ(r.participants.size(), 3u);
  EXPECT_EQ(r.participants[2].name, "heartbeat");
  EXPECT_EQ(r.participants[2].program, "/bin/swarmsim-heartbeat");
}

}  // namespace
}  // namespace swarmsim::cli
