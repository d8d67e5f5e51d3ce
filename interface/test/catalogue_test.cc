// The catalogue's mechanics with sections and a module made up for the test
// (the real catalogue, with every component, is tested in cli/test).
#include "swarmsim/scenario/catalogue.h"

#include <gtest/gtest.h>

#include <fstream>

#include "swarmsim/scenario/run_params.h"

namespace swarmsim::scenario {
namespace {

struct EchoParams {
  double gain = 2.0;
  std::string partner;
};

const params::Table<EchoParams>& EchoTable() {
  static const auto table = params::Table<EchoParams>()
                                .Number("gain", &EchoParams::gain, 0, 10, "gain")
                                .Text("partner", &EchoParams::partner, "module to echo to");
  return table;
}

const Catalogue& TestCatalogue() {
  static Catalogue* catalogue = [] {
    auto* c = new Catalogue;
    c->AddKeys(RunTable().schema()).AddSection("cosim", CosimTable().schema(), "lockstep");
    auto uavs = std::make_shared<params::Schema>();
    uavs->Int("count", 10, 1, 1000, "UAVs").Int("wings", 0, 0, 1e6, "computed: 2 x count");
    c->AddSection("uavs", uavs, "the swarm").AddList("faults", FaultTable().schema(), "faults");
    c->AddCheck(CheckFaults);
    c->AddResolver([](CheckContext& ctx) {
      ctx.resolved()["uavs"]["wings"] = 2 * ctx.resolved()["uavs"]["count"].as<int>();
    });
    ModuleDescriptor echo;
    echo.name = "echo";
    echo.program = "swarmsim-echo";
    echo.doc = "a test module";
    echo.params = EchoTable().schema();
    echo.commands.push_back(
        {"ping", "answers", [](const YAML::Node& /*scenario*/, const YAML::Node& e) {
           return e["params"]["partner"].as<std::string>().empty()
                      ? std::string("it has no partner")
                      : std::string();
         }});
    echo.check = [](CheckContext& ctx, int i) {
      const std::string key = "modules[" + std::to_string(i) + "].params.gain";
      if (ctx.resolved()["modules"][i]["params"]["gain"].as<double>() > 5)
        ctx.Error(key, "too loud");
    };
    c->AddModule(echo);
    return c;
  }();
  return *catalogue;
}

std::string ErrorOf(const std::string& text) {
  try {
    TestCatalogue().LoadFromString(text, "bad.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Catalogue, ResolvesSectionsModulesAndResolvers) {
  const Scenario s = TestCatalogue().LoadFromString("modules: [{module: echo}]", "ok.yaml");
  EXPECT_EQ(s.seed(), 1u);
  EXPECT_EQ(s.step_ns(), 10 * kNsPerMs);
  EXPECT_EQ(s.uav_count(), 10);
  EXPECT_EQ(s.resolved["modules"][0]["name"].as<std::string>(), "echo");
  EXPECT_EQ(s.resolved["modules"][0]["params"]["gain"].as<double>(), 2.0);
  EXPECT_EQ(s.resolved["uavs"]["wings"].as<int>(), 20);
}

TEST(Catalogue, ModulesAreCheckedAgainstTheirDescriptors) {
  EXPECT_EQ(ErrorOf("modules:\n  - module: dance\n"),
            "bad.yaml:2: modules[0].module: 'dance' is not one of: echo");
  EXPECT_EQ(ErrorOf("modules:\n  - module: echo\n    params: {volume: 3}\n"),
            "bad.yaml:3: modules[0].params.volume: unknown key (allowed: gain, partner)");
  EXPECT_EQ(ErrorOf("modules:\n  - module: echo\n    params:\n      gain: 7\n"),
            "bad.yaml:4: modules[0].params.gain: too loud");
  EXPECT_EQ(ErrorOf("modules:\n  - module: echo\n  - module: echo\n"),
            "bad.yaml:3: modules[1].name: 'echo' is already taken; give each module a unique name");
}

TEST(Catalogue, ModuleNamesArePlainFileNames) {
  const std::string allowed = "use letters, digits, '_', '-' and '.', not starting with '.'";
  EXPECT_EQ(ErrorOf("modules:\n  - module: echo\n    name: ../../escaped_log\n"),
            "bad.yaml:3: modules[0].name: '../../escaped_log' is not a valid name: " + allowed);
  EXPECT_EQ(ErrorOf("modules:\n  - module: echo\n    name: .hidden\n"),
            "bad.yaml:3: modules[0].name: '.hidden' is not a valid name: " + allowed);
  EXPECT_EQ(ErrorOf("modules:\n  - module: echo\n    name: 'a b'\n"),
            "bad.yaml:3: modules[0].name: 'a b' is not a valid name: " + allowed);
  EXPECT_EQ(ErrorOf("modules:\n  - module: echo\n    name: lead-2.v_1\n"), "(no error)");
}

TEST(Catalogue, ChecksReportOnTheLineOfTheKeyOrItsParent) {
  EXPECT_EQ(ErrorOf("uavs: {count: 2}\nfaults:\n  - {uav: 2, kind: gnss_loss, at_s: 5}\n"),
            "bad.yaml:3: faults[0].uav: no UAV 2 (uavs.count is 2)");
  EXPECT_EQ(ErrorOf("faults:\n  - uav: 0\n    kind: motor_failure\n"),
            "bad.yaml:2: faults[0].at_s: give exactly one of at_s and near_waypoint_m");
}

TEST(Catalogue, AcceptedCommandsFollowTheEntry) {
  const Catalogue& c = TestCatalogue();
  const Scenario s = c.LoadFromString(
      "modules: [{module: echo, name: a}, {module: echo, name: b, params: {partner: a}}]",
      "ok.yaml");
  EXPECT_TRUE(AcceptedCommands(*c.Module("echo"), s.resolved, s.module(0)).empty());
  EXPECT_EQ(AcceptedCommands(*c.Module("echo"), s.resolved, s.module(1)),
            std::vector<std::string>{"ping"});
}

TEST(Catalogue, CommandRefusalSaysWhyAModuleCannotTakeACommand) {
  const Catalogue& c = TestCatalogue();
  const Scenario s = c.LoadFromString(
      "modules: [{module: echo, name: a}, {module: echo, name: b, params: {partner: a}}]",
      "ok.yaml");
  EXPECT_EQ(CommandRefusal(c, s.resolved, "b", "ping"), "");
  EXPECT_EQ(CommandRefusal(c, s.resolved, "a", "ping"),
            "module 'a' cannot take 'ping': it has no partner");
  EXPECT_EQ(CommandRefusal(c, s.resolved, "c", "ping"),
            "no module named 'c' in the scenario, modules: a, b");
  EXPECT_EQ(CommandRefusal(c, s.resolved, "b", "pong"), "unknown command 'pong', allowed: ping");
}

TEST(Catalogue, JsonAndMarkdownDescribeEveryModule) {
  const nlohmann::json j = TestCatalogue().Json();
  ASSERT_EQ(j["modules"].size(), 1u);
  EXPECT_EQ(j["modules"][0]["program"], "swarmsim-echo");
  EXPECT_EQ(j["modules"][0]["commands"][0]["name"], "ping");
  const std::string md = TestCatalogue().Markdown();
  EXPECT_NE(md.find("## Module `echo`"), std::string::npos);
  EXPECT_NE(md.find("| `gain` | `2` | [0, 10] |  | gain |"), std::string::npos);
}

TEST(Catalogue, ResolvedFilesReadBackExactly) {
  const Scenario s =
      TestCatalogue().LoadFromString("duration_s: 12.3456789012345\nuavs: {count: 3}\n", "a.yaml");
  const Scenario again = TestCatalogue().LoadFromString(ToYaml(s), "a.resolved.yaml");
  EXPECT_EQ(ToYaml(s), ToYaml(again));
  const std::string path = ::testing::TempDir() + "resolved.yaml";
  { std::ofstream(path) << ToYaml(s); }
  const Scenario read = LoadResolved(path);
  EXPECT_EQ(read.resolved["duration_s"].as<double>(), 12.3456789012345);
  EXPECT_EQ(read.resolved["uavs"]["wings"].as<int>(), 6);
}

}  // namespace
}  // namespace swarmsim::scenario
