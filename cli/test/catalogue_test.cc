// The whole scenario catalogue: every section and module, as `swarmsim validate` sees it.
#include "swarmsim/cli/catalogue.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>

#include "swarmsim/cli/python_module.h"
#include "swarmsim/scenario/overrides.h"

namespace swarmsim::scenario {
namespace {

Scenario LoadFromString(const std::string& text, const std::string& path) {
  return cli::ScenarioCatalogue().LoadFromString(text, path);
}

std::string ErrorOf(const std::string& text) {
  try {
    LoadFromString(text, "bad.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Scenario, EmptyFileResolvesToDefaults) {
  Scenario s = LoadFromString("{}", "empty.yaml");
  EXPECT_EQ(s.seed(), 1u);
  EXPECT_EQ(s.step_ns(), 10'000'000);
  EXPECT_EQ(s.duration_ns(), 60'000'000'000);
  EXPECT_EQ(s.uav_count(), 10);
  EXPECT_EQ(s.resolved["radio"]["model"].as<std::string>(), "dcf_80211");
  EXPECT_EQ(s.resolved["outputs"]["trajectory_rate_hz"].as<double>(), 10.0);
  EXPECT_EQ(s.initial_positions().size(), 10u);
}

TEST(Scenario, ResolvedYamlRoundTripsExactly) {
  Scenario s = LoadFromString("duration_s: 12.3456789012345\nuavs: {count: 3}\n", "a.yaml");
  Scenario again = LoadFromString(ToYaml(s), "a.resolved.yaml");
  EXPECT_EQ(ToYaml(s), ToYaml(again));
  EXPECT_EQ(again.resolved["duration_s"].as<double>(), 12.3456789012345);
}

// A MUSCOP mission of 4 UAVs whose params end with `extra` (line 7 on).
std::string MuscopScenario(const std::string& extra) {
  return "uavs: {count: 4}\n"
         "modules:\n"
         "  - module: muscop\n"
         "    params:\n"
         "      start: ground\n"
         "      waypoints: [{east_m: 0, north_m: 0, up_m: 10}]\n" +
         extra;
}

TEST(Scenario, ALandingSpacingThatMakesCollisionsLikelyIsAWarning) {
  EXPECT_EQ(LoadFromString(MuscopScenario("      landing_spacing_m: 2\n"), "m.yaml").warnings,
            std::vector<std::string>{
                "m.yaml:7: modules[0].params.landing_spacing_m: warning: slaves land 2 m apart, "
                "closer than 6.9 m (the vehicle's diameter + 3 x sqrt(2) x "
                "engine.sensors.gnss_sigma_horizontal_m 1.5 m): UAVs are likely to collide while "
                "landing"});
  EXPECT_EQ(LoadFromString(MuscopScenario("      landing_spacing_m: 0\n"), "m.yaml").warnings.size(),
            1u);
  // The default, a safe spacing, a precise GNSS, or landing below the last waypoint: no warning.
  EXPECT_TRUE(LoadFromString(MuscopScenario(""), "m.yaml").warnings.empty());
  EXPECT_TRUE(LoadFromString(MuscopScenario("      landing_spacing_m: 7\n"), "m.yaml").warnings.empty());
  EXPECT_TRUE(LoadFromString("engine: {sensors: {gnss_sigma_horizontal_m: 0.05}}\n" +
                                 MuscopScenario("      landing_spacing_m: 2\n"),
                             "m.yaml")
                  .warnings.empty());
  EXPECT_TRUE(LoadFromString(MuscopScenario("      landing_spacing_m: 2\n      land_at: own_slot\n"),
                             "m.yaml")
                  .warnings.empty());
  EXPECT_EQ(ErrorOf(MuscopScenario("      landing_spacing_m: -0.5\n")),
            "bad.yaml:7: modules[0].params.landing_spacing_m: -1 (auto) or a distance >= 0 [m], "
            "not -0.5");
}

TEST(Scenario, UnknownKeyNamesFileLineAndAllowedKeys) {
  EXPECT_EQ(ErrorOf("seed: 3\ncosim:\n  stepms: 5\n"),
            "bad.yaml:3: cosim.stepms: unknown key (allowed: step_ms, timeout_s, "
            "startup_timeout_s, end_when_done, transport, cpu_affinity)");
}

TEST(Scenario, WrongTypeIsRejected) {
  EXPECT_EQ(ErrorOf("uavs:\n  count: many\n"), "bad.yaml:2: uavs.count: expected an integer, got 'many'");
  EXPECT_EQ(ErrorOf("duration_s: [1, 2]\n"), "bad.yaml:1: duration_s: expected a number, got a list");
}

TEST(Scenario, OutOfRangeIsRejected) {
  EXPECT_EQ(ErrorOf("cosim: {step_ms: 0}\n"), "bad.yaml:1: cosim.step_ms: 0 is out of range [0.1, 1000]");
}

TEST(Scenario, BadEnumListsChoices) {
  EXPECT_EQ(ErrorOf("\nradio:\n  model: telepathy\n"),
            "bad.yaml:3: radio.model: 'telepathy' is not one of: ideal, range, ardusim_80211a, dcf_80211");
}

TEST(Scenario, EveryErrorIsReportedOnItsOwnLine) {
  EXPECT_EQ(ErrorOf("seed: -1\nuavs: {count: 0}\n"),
            "bad.yaml:1: seed: -1 is out of range [0, 9.2e+18]\n"
            "bad.yaml:2: uavs.count: 0 is out of range [1, 3000]");
}

TEST(Scenario, ModulesAreCheckedAgainstTheirOwnParameters) {
  EXPECT_EQ(ErrorOf("modules:\n  - module: heartbeat\n    params: {period: 5}\n"),
            "bad.yaml:3: modules[0].params.period: unknown key (allowed: takeoff_altitude_m, "
            "period_ms, payload_bytes, hover_s)");
  EXPECT_EQ(ErrorOf("modules:\n  - module: dance\n"),
            "bad.yaml:2: modules[0].module: 'dance' is not one of: heartbeat, landing, muscop, python, reconfig, takeoff");
  EXPECT_EQ(ErrorOf("modules:\n  - params: {}\n"), "bad.yaml:2: modules[0].module: missing (required)");
}

TEST(Scenario, PythonModulesNeedAScriptAndTakeAnyArgs) {
  EXPECT_EQ(ErrorOf("modules:\n  - module: python\n    params: {args: {a: 1}}\n"),
            "bad.yaml:3: modules[0].params.script: missing (required)");
  Scenario s = LoadFromString(
      "modules:\n  - module: python\n    params:\n      script: bindings/python/examples/waypoints.py\n"
      "      args: {speed_mps: 3, names: [a, b], nested: {k: v}}\n",
      "ok.yaml");
  const YAML::Node params = s.resolved["modules"][0]["params"];
  EXPECT_EQ(params["script"].as<std::string>(), "bindings/python/examples/waypoints.py");
  EXPECT_EQ(params["args"]["names"][1].as<std::string>(), "b");
  EXPECT_EQ(params["args"]["nested"]["k"].as<std::string>(), "v");
  EXPECT_EQ(s.resolved["modules"][0]["name"].as<std::string>(), "python");
}

TEST(Scenario, AReconfigurationTriggeredByACommandNeedsAPythonSender) {
  EXPECT_EQ(ErrorOf("modules:\n  - module: takeoff\n  - module: reconfig\n    params:\n"
                    "      trigger: command\n"),
            "bad.yaml:5: modules[1].params.trigger: 'command' needs a sender: add a module: python "
            "that calls act.module_command (docs/python.md)");
  EXPECT_EQ(ErrorOf("modules:\n  - module: reconfig\n    params: {trigger: radio}\n"),
            "bad.yaml:3: modules[0].params.trigger: 'radio' is not one of: time, command");
  Scenario s = LoadFromString(
      "modules:\n  - module: reconfig\n    params: {trigger: command}\n"
      "  - module: python\n    params: {script: bindings/python/examples/reconfigure_command.py}\n",
      "ok.yaml");
  EXPECT_EQ(s.resolved["modules"][0]["params"]["trigger"].as<std::string>(), "command");
}

TEST(Scenario, TerrainFollowingNeedsADem) {
  EXPECT_EQ(ErrorOf("modules:\n  - module: muscop\n    params:\n      waypoints: [{east_m: 1}]\n"
                    "      terrain_following: {enabled: true}\n"),
            "bad.yaml:5: modules[0].params.terrain_following.enabled: needs a terrain: set world.dem");
  const YAML::Node tf = LoadFromString("modules:\n  - module: muscop\n    params:\n      waypoints: [{east_m: 1}]\n",
                                       "ok.yaml")
                            .resolved["modules"][0]["params"]["terrain_following"];
  EXPECT_FALSE(tf["enabled"].as<bool>());
  EXPECT_EQ(tf["look_ahead_m"].as<double>(), 8.0);  // thesis: 8 m rural, 4 m mountain
  EXPECT_EQ(tf["kp"].as<double>(), 1.5);
  EXPECT_EQ(tf["kd"].as<double>(), 1.9);
}

TEST(Scenario, DuplicateModuleNamesAreRejected) {
  EXPECT_EQ(ErrorOf("modules:\n  - module: heartbeat\n  - module: heartbeat\n"),
            "bad.yaml:3: modules[1].name: 'heartbeat' is already taken; give each module a unique name");
}

TEST(Scenario, FaultsNeedAnExistingUavAndOneTrigger) {
  EXPECT_EQ(ErrorOf("uavs: {count: 2}\nfaults:\n  - {uav: 2, kind: gnss_loss, at_s: 5}\n"),
            "bad.yaml:3: faults[0].uav: no UAV 2 (uavs.count is 2)");
  EXPECT_EQ(ErrorOf("faults:\n  - uav: 0\n    kind: motor_failure\n"),
            "bad.yaml:2: faults[0].at_s: give exactly one of at_s and near_waypoint_m");
  EXPECT_EQ(ErrorOf("faults:\n  - {uav: 0, kind: radio_off, near_waypoint_m: 15}\n"),
            "bad.yaml:2: faults[0].near_waypoint_m: radio faults take at_s only");
  EXPECT_EQ(ErrorOf("modules:\n  - module: heartbeat\nfaults:\n"
                    "  - {uav: 0, kind: gnss_loss, near_waypoint_m: 15, goto_index: 2, goto_module: muscop}\n"),
            "bad.yaml:4: faults[0].goto_module: no module named 'muscop' in modules");
}

TEST(Scenario, DataFilesMustExistAndBecomeAbsolute) {
  EXPECT_EQ(ErrorOf("world: {dem: nowhere.asc}\n"),
            "bad.yaml:1: world.dem: no such file 'nowhere.asc' (relative paths start at the input file's folder)");
  Scenario s = LoadFromString("uavs: {count: 1, center_m: [5000, 5000, 0]}\n"
                              "world: {buildings: ../../scenarios/comms_stress/canyon_buildings.geojson}\n",
                              "cli/test/x.yaml");
  const std::string path = s.resolved["world"]["buildings"].as<std::string>();
  EXPECT_EQ(path.front(), '/');
  EXPECT_TRUE(path.ends_with("scenarios/comms_stress/canyon_buildings.geojson")) << path;
}

// A file in the temporary folder with `text`; its absolute path.
std::string TempFile(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(Scenario, ValidateRefusesWorldFilesTheRunWouldRefuse) {
  // OSM-style footprints without height or building:levels, and no default height.
  const std::string heightless = TempFile(
      "catalogue_test_heightless.geojson",
      R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
          "geometry": {"type": "Polygon", "coordinates": [[[0,0],[10,0],[10,10],[0,10],[0,0]]]}}]})");
  EXPECT_EQ(ErrorOf("world:\n  buildings: " + heightless + "\n"),
            "bad.yaml:2: world.buildings: " + heightless +
                ": features[0]: no height or building:levels and no default height");
  const std::string dem = TempFile("catalogue_test_bad.asc", "ncols 2\nnrows x\n");
  EXPECT_EQ(ErrorOf("world: {dem: " + dem + "}\n").rfind("bad.yaml:1: world.dem: " + dem + ":2: ", 0), 0u)
      << ErrorOf("world: {dem: " + dem + "}\n");
  // Grids the engine's heightfield cannot take (+inf heights once were the result).
  const std::string nodata = TempFile("catalogue_test_nodata.asc",
                                      "ncols 2\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 1\n"
                                      "NODATA_value -9999\n-9999 -9999\n-9999 -9999\n");
  EXPECT_EQ(ErrorOf("world: {dem: " + nodata + "}\n"),
            "bad.yaml:1: world.dem: " + nodata + ":8: heights: every sample is NODATA");
  EXPECT_EQ(ErrorOf("world: {dem: /proc/self/environ}\n"),
            "bad.yaml:1: world.dem: /proc/self/environ:0: not a DEM: neither an ESRI ASCII grid (it "
            "opens with a header key: ncols, nrows, xllcorner, ...) nor a raster GDAL reads");
}

TEST(Scenario, ValidateRefusesAUavStartingInsideABuilding) {
  // A 10 m square east of the origin; a line of 3 UAVs 10 m apart stands at x = -10, 0, 10.
  const std::string house = TempFile(
      "catalogue_test_house.geojson",
      R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"height": 6},
          "geometry": {"type": "Polygon", "coordinates": [[[5,-5],[15,-5],[15,5],[5,5],[5,-5]]]}}]})");
  EXPECT_EQ(ErrorOf("uavs: {count: 3, layout: line, spacing_m: 10}\nworld:\n  buildings: " + house +
                    "\n"),
            "bad.yaml:1: uavs.positions_m: UAV 2 starts inside building 0 of " + house);
  // The engine stands every UAV on the terrain, whatever z the layout gives.
  EXPECT_EQ(ErrorOf("uavs: {count: 3, layout: line, spacing_m: 10, center_m: [0, 0, 20]}\n"
                    "world:\n  buildings: " + house + "\n"),
            "bad.yaml:1: uavs.positions_m: UAV 2 starts inside building 0 of " + house);
}

// `path` loaded with the --set texts `sets`; the error text, or "(no error)".
std::string SetErrorOf(const std::string& path, const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  try {
    for (const std::string& text : sets) overrides.push_back(ParseOverride(text));
    cli::ScenarioCatalogue().Load(path, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Scenario, SetValuesAreAppliedBeforeValidationAndErrorsNameTheirSet) {
  const std::string quickstart = "scenarios/quickstart.yaml";  // tests run in the source tree
  std::vector<Override> overrides;
  for (const char* text : {"uavs.count=7", "modules.0.params.period_ms=100", "uavs.center_m=[5, 0, 0]",
                           "outputs.lcm_log=true"})
    overrides.push_back(ParseOverride(text));
  const Scenario s = cli::ScenarioCatalogue().Load(quickstart, overrides);
  EXPECT_EQ(s.uav_count(), 7);
  EXPECT_EQ(s.resolved["modules"][0]["params"]["period_ms"].as<double>(), 100);
  EXPECT_EQ(s.resolved["uavs"]["center_m"][0].as<double>(), 5);
  EXPECT_TRUE(s.resolved["outputs"]["lcm_log"].as<bool>());

  EXPECT_EQ(SetErrorOf(quickstart, {"uavs.count=abc"}),
            "--set uavs.count=abc: uavs.count: expected an integer, got 'abc'");
  EXPECT_EQ(SetErrorOf(quickstart, {"modules.0.params.period_ms=-5"}),
            "--set modules.0.params.period_ms=-5: modules[0].params.period_ms: -5 is out of range "
            "[1, 60000]");
  EXPECT_EQ(SetErrorOf(quickstart, {"uavs.colour=red"}).rfind("--set uavs.colour=red: uavs.colour: unknown key", 0),
            0u);
  EXPECT_EQ(SetErrorOf(quickstart, {"modules.3.params.period_ms=1"}),
            "--set modules.3.params.period_ms=1: no item 3 in the list of 1");
  EXPECT_EQ(SetErrorOf(quickstart, {"uavs.count"}), "--set uavs.count: expected key.path=value");
  EXPECT_EQ(SetErrorOf(quickstart, {"uavs..count=3"}), "--set uavs..count=3: empty key segment in 'uavs..count'");
}

TEST(Scenario, ExcludedEventKindsAreWords) {
  EXPECT_EQ(ErrorOf("outputs: {exclude_events: 'command_accepted, near miss'}\n"),
            "bad.yaml:1: outputs.exclude_events: 'near miss' is not an event kind (letters, digits "
            "and _, separated by commas)");
  EXPECT_EQ(ErrorOf("outputs: {exclude_events: 'command_accepted,command_completed'}\n"), "(no error)");
}

TEST(Scenario, ValidateRefusesAMuscopMissionTheRunWouldRefuse) {
  const std::string mission = TempFile("catalogue_test_mission.waypoints",
                                       "QGC WPL 110\n1\t0\t3\t178\t0\t0\t0\t0\t39.48\t-0.34\t0\t1\n");
  EXPECT_EQ(ErrorOf("modules:\n  - module: muscop\n    params:\n      mission_file: " + mission + "\n"),
            "bad.yaml:4: modules[0].params.mission_file: " + mission +
                ":2: command: 178 is not supported, allowed: 16 NAV_WAYPOINT, 20 RTL, 21 LAND, 22 TAKEOFF");
  EXPECT_EQ(ErrorOf("modules:\n  - module: muscop\n"),
            "bad.yaml:2: modules[0].params.waypoints: the mission is empty: give `waypoints` or "
            "`mission_file`");
}

TEST(Scenario, APythonScriptFileMustExistADottedModuleNeedNot) {
  EXPECT_EQ(ErrorOf("modules:\n  - module: python\n    params: {script: nothere.py}\n"),
            "bad.yaml:3: modules[0].params.script: no such file 'nothere.py' (relative paths start at "
            "the input file's folder)");
  EXPECT_EQ(ErrorOf("modules:\n  - module: python\n    params: {script: my_package.agents}\n"),
            "(no error)");
}

TEST(Scenario, AnEmptyPythonScriptIsRefused) {
  const std::string neither =
      " is neither a .py file nor a dotted Python module name (e.g. my_agents or pkg.agents)";
  EXPECT_EQ(ErrorOf("modules:\n  - module: python\n    params: {script: \"\"}\n"),
            "bad.yaml:3: modules[0].params.script: ''" + neither);
  EXPECT_EQ(ErrorOf("modules:\n  - module: python\n    params: {script: pkg..agents}\n"),
            "bad.yaml:3: modules[0].params.script: 'pkg..agents'" + neither);
}

TEST(Scenario, APythonScriptNextToABareScenarioFileNameIsFound) {
  // `swarmsim run circle.yaml` in the scenario's own folder: the path has no folder part.
  const YAML::Node entry = YAML::Load("{module: python, params: {script: circle.py}}");
  const LaunchContext context{"circle.yaml", "/nowhere/bin",
                              [](const std::string&) { return std::optional<std::string>("py"); }};
  const Launch launch = cli::PythonModuleDescriptor().launch(entry, context);
  ASSERT_EQ(launch.leading_args.size(), 3u);
  EXPECT_EQ(launch.leading_args[2], (std::filesystem::current_path() / "circle.py").string());
}

TEST(Scenario, SyntaxErrorHasALine) {
  EXPECT_EQ(ErrorOf("seed: 1\ncosim: {step_ms: 10\n"),
            "bad.yaml:3: (syntax): end of map flow not found");
}

TEST(Scenario, GridLayoutIsCentredWithTheRequestedSpacing) {
  Scenario s = LoadFromString("uavs: {count: 4, spacing_m: 10, center_m: [100, 0, 0]}", "g.yaml");
  const std::vector<Vec3> p = s.initial_positions();
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], Vec3(95, -5, 0));
  EXPECT_EQ(p[3], Vec3(105, 5, 0));
}

TEST(Scenario, GivenPositionsAreKeptAndMustCoverEveryUav) {
  Scenario s = LoadFromString("uavs: {count: 2, positions_m: [[1, 2, 3], [4, 5, 6]]}", "p.yaml");
  EXPECT_EQ(s.initial_positions()[1], Vec3(4, 5, 6));
  EXPECT_EQ(ErrorOf("uavs:\n  count: 3\n  positions_m: [[1, 2, 3]]\n"),
            "bad.yaml:3: uavs.positions_m: 1 positions for uavs.count 3 UAVs; give one per UAV or none");
}

TEST(Scenario, FormationLayoutErrorsNameTheirKey) {
  EXPECT_EQ(ErrorOf("uavs:\n  count: 5\n  layout: two_clusters\n  clusters: {small_count: 5}\n"),
            "bad.yaml:4: uavs.clusters.small_count: 5 is not allowed, it must be below uavs.count (5)");
}

TEST(Scenario, TheSchemaJsonListsEveryModuleWithItsCommands) {
  const nlohmann::json j = cli::ScenarioCatalogue().Json();
  std::vector<std::string> names;
  for (const auto& m : j["modules"]) names.push_back(m["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"heartbeat", "landing", "muscop", "python", "reconfig",
                                             "takeoff"}));
  EXPECT_EQ(j["modules"][2]["commands"][0]["name"], "reconfigure");
  EXPECT_TRUE(j["modules"][3]["sends_commands"].get<bool>());
}

}  // namespace
}  // namespace swarmsim::scenario
