// The run plan: what `swarmsim run` will start, on which bus, with which files,
// computed without starting anything.
#include "swarmsim/cli/run_plan.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <map>

#include "swarmsim/cli/catalogue.h"

namespace swarmsim::cli {
namespace {

using Args = std::vector<std::string>;

// A machine with a programs' folder, a fixed run id, the given environment and a free
// port that counts how often it was asked for.
struct FakeHost {
  std::map<std::string, std::string> variables;
  int port_requests = 0;

  PlanEnvironment Environment() {
    return PlanEnvironment{"/opt/swarmsim/bin", "0badcafe",
                           [this](const std::string& name) -> std::optional<std::string> {
                             const auto it = variables.find(name);
                             if (it == variables.end()) return std::nullopt;
                             return it->second;
                           },
                           [this] {
                             ++port_requests;
                             return 41234;
                           }};
  }
};

scenario::Scenario Load(const std::string& text) {
  return ScenarioCatalogue().LoadFromString(text, "/scenarios/flight.yaml");
}

RunOptions Options(const std::string& out = "runs/x") {
  RunOptions o;
  o.scenario_path = "/scenarios/flight.yaml";
  o.out_dir = out;
  return o;
}

std::string PlanError(const scenario::Scenario& s, const RunOptions& options, FakeHost& host) {
  try {
    PlanRun(s, options, host.Environment());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kHeartbeatAndPython =
    "modules:\n"
    "  - module: heartbeat\n"
    "  - module: python\n"
    "    name: station\n"
    "    params: {script: agents.station}\n";  // a dotted module name: no file to find

TEST(RunPlan, EngineNetsimThenOneParticipantPerModuleInIdOrder) {
  FakeHost host;
  host.variables["SWARMSIM_PYTHON"] = "/usr/bin/python3";
  const RunPlan plan = PlanRun(Load(kHeartbeatAndPython), Options(), host.Environment());
  ASSERT_EQ(plan.participants.size(), 4u);
  const std::vector<std::tuple<int, std::string, std::string, int, bool>> expected{
      {1, "engine", "/opt/swarmsim/bin/swarmsim-engine", -1, false},
      {2, "netsim", "/opt/swarmsim/bin/swarmsim-netsim", -1, false},
      {3, "heartbeat", "/opt/swarmsim/bin/swarmsim-heartbeat", 0, true},
      {4, "station", "/usr/bin/python3", 1, true}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const ParticipantPlan& p = plan.participants[i];
    EXPECT_EQ(std::make_tuple(p.id, p.process.name, p.process.program, p.module_index, p.finisher),
              expected[i]);
    EXPECT_EQ(p.process.log_path, "runs/x/logs/" + p.process.name + ".log");
  }
  EXPECT_EQ(plan.NamesById(),
            (std::map<std::int32_t, std::string>{
                {0, "swarmsim"}, {1, "engine"}, {2, "netsim"}, {3, "heartbeat"}, {4, "station"}}));
}

TEST(RunPlan, EveryParticipantGetsTheBusTheRunAndItsPlace) {
  FakeHost host;
  host.variables["SWARMSIM_PYTHON"] = "/usr/bin/python3";
  RunOptions options = Options();
  options.bus_loss = 0.05;
  const RunPlan plan = PlanRun(Load(std::string("cosim: {timeout_s: 30}\n") + kHeartbeatAndPython),
                               options, host.Environment());
  const Args common{"--shm-bus", "swarmsim-0badcafe", "--run-id", "0badcafe"};
  auto expected = [&](std::initializer_list<std::string> lead, const std::string& id,
                      const std::string& name, Args tail) {
    Args args(lead);
    args.insert(args.end(), common.begin(), common.end());
    args.insert(args.end(),
                {"--id", id, "--name", name, "--scenario", "runs/x/scenario.resolved.yaml", "--out",
                 "runs/x", "--coordinator-timeout", "75.000000"});
    args.insert(args.end(), tail.begin(), tail.end());
    args.insert(args.end(), {"--bus-loss", "0.050000"});
    return args;
  };
  EXPECT_EQ(plan.participants[0].process.args, expected({}, "1", "engine", {}));
  EXPECT_EQ(plan.participants[2].process.args,
            expected({}, "3", "heartbeat", {"--module-index", "0"}));
  // A Python module: the interpreter runs swarmsim.module on the script (a file's path
  // would start at the scenario file's folder: catalogue_test).
  EXPECT_EQ(plan.participants[3].process.args,
            expected({"-m", "swarmsim.module", "agents.station"}, "4", "station",
                     {"--module-index", "1"}));
}

TEST(RunPlan, TheCoordinatorTimeoutIsAtLeastTenSeconds) {
  FakeHost host;
  const RunPlan plan = PlanRun(Load("{}"), Options(), host.Environment());
  const Args& args = plan.participants[1].process.args;
  EXPECT_EQ(args.at(args.size() - 1), "10.000000");  // 2.5 x the default 3 s is less
  EXPECT_EQ(args.at(args.size() - 2), "--coordinator-timeout");
}

TEST(RunPlan, SharedMemoryUnlessLcmIsAsked) {
  FakeHost host;
  const RunPlan plan =
      PlanRun(Load("modules:\n  - module: heartbeat\n"), Options(), host.Environment());
  EXPECT_EQ(plan.bus.kind, Bus::kShm);
  EXPECT_EQ(plan.bus.address, "swarmsim-0badcafe");
  EXPECT_EQ(plan.bus.Uri(), "shm://swarmsim-0badcafe");
  EXPECT_EQ(plan.bus.reason, "cosim.transport: auto, one host");
  EXPECT_EQ(plan.participants[0].process.args[0], "--shm-bus");
  EXPECT_EQ(plan.participants[0].process.args[1], "swarmsim-0badcafe");
  EXPECT_EQ(host.port_requests, 0);

  // A Python module is a participant like any other: it joins the shared-memory bus.
  host.variables["SWARMSIM_PYTHON"] = "/usr/bin/python3";
  const RunPlan python = PlanRun(Load(kHeartbeatAndPython), Options(), host.Environment());
  EXPECT_EQ(python.bus.kind, Bus::kShm);
  EXPECT_EQ(python.bus.reason, "cosim.transport: auto, one host");
  EXPECT_EQ(python.participants[3].process.args[3], "--shm-bus");
  EXPECT_EQ(host.port_requests, 0);
  const RunPlan shm = PlanRun(Load(std::string("cosim: {transport: shm}\n") + kHeartbeatAndPython),
                              Options(), host.Environment());
  EXPECT_EQ(shm.bus.kind, Bus::kShm);
  EXPECT_EQ(shm.bus.reason, "cosim.transport: shm");
}

TEST(RunPlan, TheCommandLineChoosesTheBusOverTheScenario) {
  FakeHost host;
  RunOptions options = Options();
  options.transport = scenario::TransportKind::kLcm;
  const RunPlan plan = PlanRun(Load("cosim: {transport: shm}\n"), options, host.Environment());
  EXPECT_EQ(plan.bus.kind, Bus::kLcm);
  EXPECT_EQ(plan.bus.reason, "--transport lcm");
  EXPECT_EQ(plan.scenario.resolved["cosim"]["transport"].as<std::string>(), "lcm");
  const RunPlan shm = PlanRun(Load("cosim: {transport: shm}\n"), Options(), host.Environment());
  EXPECT_EQ(shm.bus.reason, "cosim.transport: shm");
}

TEST(RunPlan, LcmCarriesAPythonModuleWhenAsked) {
  FakeHost host;
  host.variables["SWARMSIM_PYTHON"] = "/usr/bin/python3";
  RunOptions options = Options();
  options.transport = scenario::TransportKind::kLcm;
  const RunPlan plan = PlanRun(Load(kHeartbeatAndPython), options, host.Environment());
  EXPECT_EQ(plan.bus.kind, Bus::kLcm);
  EXPECT_EQ(plan.bus.Uri(), "udpm://239.255.76.67:41234?ttl=0");
  EXPECT_EQ(plan.participants[3].process.args[3], "--lcm-url");
  EXPECT_EQ(host.port_requests, 1);
}

TEST(RunPlan, TheLcmChunkSizeReachesEveryParticipant) {
  FakeHost host;
  host.variables["SWARMSIM_PYTHON"] = "/usr/bin/python3";
  RunOptions options = Options();
  options.transport = scenario::TransportKind::kLcm;
  options.bus_chunk_bytes = 4096;
  const RunPlan lcm = PlanRun(Load(kHeartbeatAndPython), options, host.Environment());
  EXPECT_EQ(lcm.bus_chunk_bytes, 4096u);
  for (const ParticipantPlan& p : lcm.participants) {
    const std::vector<std::string>& args = p.process.args;
    auto flag = std::find(args.begin(), args.end(), "--bus-chunk-bytes");
    ASSERT_NE(flag, args.end()) << p.process.name;
    EXPECT_EQ(*std::next(flag), "4096") << p.process.name;
  }
  options.transport = scenario::TransportKind::kShm;  // the shared-memory bus has no chunks
  const RunPlan shm = PlanRun(Load(kHeartbeatAndPython), options, host.Environment());
  for (const ParticipantPlan& p : shm.participants) {
    EXPECT_EQ(std::count(p.process.args.begin(), p.process.args.end(), "--bus-chunk-bytes"), 0);
  }
}

TEST(RunPlan, APythonModuleNeedsAnInterpreter) {
  FakeHost host;  // no SWARMSIM_PYTHON, and no /opt/.venv
  EXPECT_EQ(PlanError(Load(kHeartbeatAndPython), Options(), host),
            "module: python needs an interpreter with the swarmsim package: set SWARMSIM_PYTHON "
            "or run scripts/setup-deps.sh (creates /opt/.venv/bin/python)");
}

TEST(RunPlan, TheLcmPortIsPinnedByTheEnvironmentOrFree) {
  FakeHost host;
  RunOptions options = Options();
  options.transport = scenario::TransportKind::kLcm;
  host.variables["SWARMSIM_LCM_PORT"] = "7667";
  EXPECT_EQ(PlanRun(Load("{}"), options, host.Environment()).bus.address,
            "udpm://239.255.76.67:7667?ttl=0");
  EXPECT_EQ(host.port_requests, 0);
  host.variables["SWARMSIM_LCM_PORT"] = "76x";
  EXPECT_EQ(PlanError(Load("{}"), options, host),
            "SWARMSIM_LCM_PORT: '76x' is not a UDP port of the bus (1 to 65534: the next port is used too)");
  host.variables["SWARMSIM_LCM_PORT"] = "70000";
  EXPECT_EQ(PlanError(Load("{}"), options, host),
            "SWARMSIM_LCM_PORT: '70000' is not a UDP port of the bus (1 to 65534: the next port is used too)");
  host.variables["SWARMSIM_LCM_PORT"] = "65535";
  EXPECT_EQ(PlanError(Load("{}"), options, host),
            "SWARMSIM_LCM_PORT: '65535' is not a UDP port of the bus (1 to 65534: the next port is used too)");
  host.variables["SWARMSIM_LCM_PORT"] = "65534";
  EXPECT_EQ(PlanRun(Load("{}"), options, host.Environment()).bus.address,
            "udpm://239.255.76.67:65534?ttl=0");
  host.variables.erase("SWARMSIM_LCM_PORT");
  EXPECT_EQ(PlanRun(Load("{}"), options, host.Environment()).bus.address,
            "udpm://239.255.76.67:41234?ttl=0");
  EXPECT_EQ(host.port_requests, 1);
}

TEST(RunPlan, OptionsApplyToACopyOfTheScenario) {
  FakeHost host;
  const scenario::Scenario validated = Load("seed: 3\n");
  RunOptions options = Options();
  options.seed = 9;
  options.cpu_affinity = scenario::CpuAffinity::kNone;
  const RunPlan plan = PlanRun(validated, options, host.Environment());
  EXPECT_EQ(plan.run.seed, 9u);
  EXPECT_EQ(plan.scenario.seed(), 9u);
  EXPECT_EQ(plan.scenario.resolved["cosim"]["cpu_affinity"].as<std::string>(), "none");
  EXPECT_FALSE(plan.pin_cpus);
  EXPECT_EQ(validated.seed(), 3u);
  EXPECT_EQ(validated.resolved["cosim"]["cpu_affinity"].as<std::string>(), "auto");
  EXPECT_TRUE(PlanRun(validated, Options(), host.Environment()).pin_cpus);
}

TEST(RunPlan, TheOutputFolderIsTheOptionOrNamedAfterTheScenarioFile) {
  RunOptions options = Options("");
  options.scenario_path = "scenarios/muscop/control.yaml";
  EXPECT_EQ(OutputDir(options), "runs/control");
  options.out_dir = "/tmp/out";
  EXPECT_EQ(OutputDir(options), "/tmp/out");
  FakeHost host;
  const OutputFiles files = PlanRun(Load("{}"), options, host.Environment()).files;
  EXPECT_EQ(files.dir, "/tmp/out");
  EXPECT_EQ(files.logs_dir, "/tmp/out/logs");
  EXPECT_EQ(files.resolved_scenario, "/tmp/out/scenario.resolved.yaml");
  EXPECT_EQ(files.run_json, "/tmp/out/run.json");
  EXPECT_EQ(files.events, "/tmp/out/events.jsonl");
  EXPECT_EQ(files.trajectories, "/tmp/out/trajectories.csv");
  EXPECT_EQ(files.radio, "/tmp/out/radio.csv");
  EXPECT_EQ(files.lcm_log, "");
  EXPECT_EQ(files.stale,
            (Args{"/tmp/out/run.json", "/tmp/out/events.jsonl", "/tmp/out/trajectories.csv",
                  "/tmp/out/radio.csv", "/tmp/out/lcm.log"}));
  EXPECT_EQ(PlanRun(Load("outputs: {lcm_log: true}\n"), options, host.Environment()).files.lcm_log,
            "/tmp/out/lcm.log");
}

TEST(RunPlan, TheCoordinatorGetsTheLockstepOfTheScenario) {
  FakeHost host;
  RunOptions options = Options();
  options.realtime_factor = 2;
  const RunPlan plan = PlanRun(Load("duration_s: 12.5\n"
                                    "cosim: {step_ms: 5, timeout_s: 0.25, startup_timeout_s: 7, "
                                    "end_when_done: false}\n"
                                    "modules:\n  - module: heartbeat\n"),
                               options, host.Environment());
  const cosim::CoordinatorOptions& co = plan.coordinator;
  EXPECT_EQ(co.run_id, "0badcafe");
  EXPECT_EQ(co.step_ns, 5'000'000);
  EXPECT_EQ(co.end_ns, 12'500'000'000);
  EXPECT_FALSE(co.end_when_done);
  EXPECT_EQ(co.participant_timeout, std::chrono::milliseconds(250));
  EXPECT_EQ(co.startup_timeout, std::chrono::milliseconds(7000));
  EXPECT_EQ(co.realtime_factor, 2);
  ASSERT_EQ(co.participants.size(), 3u);
  EXPECT_EQ(co.participants[2].id, 3);
  EXPECT_EQ(co.participants[2].name, "heartbeat");
  EXPECT_TRUE(co.participants[2].finisher);
  EXPECT_FALSE(co.participants[0].finisher);
  EXPECT_EQ(co.observe, (Args{"EVENTS", "SWARM_STATE", "METRICS"}));
  EXPECT_FALSE(co.observe_all);
  EXPECT_TRUE(PlanRun(Load("outputs: {lcm_log: true}\n"), options, host.Environment())
                  .coordinator.observe_all);
}

TEST(RunPlan, QuietRunsDrawNoProgress) {
  FakeHost host;
  RunOptions options = Options();
  EXPECT_TRUE(PlanRun(Load("{}"), options, host.Environment()).progress);
  options.quiet = true;
  EXPECT_FALSE(PlanRun(Load("{}"), options, host.Environment()).progress);
}

}  // namespace
}  // namespace swarmsim::cli
