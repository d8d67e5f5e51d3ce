// The scenario schema, section by section. docs/scenario.md describes the same keys.
#include <memory>

#include "swarmsim/scenario/scenario.h"

namespace swarmsim::scenario {

namespace {


std::shared_ptr<Schema> CosimSchema() {
  auto s = std::make_shared<Schema>();
  s->Double("step_ms", 10.0, 0.1, 1000.0, "exchange step of the lockstep [ms]")
      .Double("timeout_s", 3.0, 0.1, 3600.0,
              "a participant silent this long during a step fails the run [s]")
      .Double("startup_timeout_s", 30.0, 1.0, 3600.0, "time every participant has to join [s]")
      .Bool("end_when_done", true, "end the run early once every algorithm module is done");
  return s;
}

std::shared_ptr<Schema> OriginSchema() {
  auto s = std::make_shared<Schema>();
  s->Double("lat_deg", 39.4823, -90.0, 90.0, "WGS84 latitude of the local ENU origin [deg]")
      .Double("lon_deg", -0.3464, -180.0, 180.0, "WGS84 longitude of the origin [deg]")
      .Double("alt_m", 0.0, -500.0, 9000.0, "altitude of the origin above the ellipsoid [m]");
  return s;
}

std::shared_ptr<Schema> UavsSchema() {
  auto s = std::make_shared<Schema>();
  s->Int("count", 10, 1, 100000, "number of UAVs")
      .Enum("layout", "grid", {"grid", "line"}, "ground layout before take-off")
      .Double("spacing_m", 10.0, 0.5, 1e5, "distance between neighbours on the ground [m]")
      .Vec3("center_m", std::array<double, 3>{0, 0, 0}, "centre of the ground layout, ENU [m]");
  return s;
}

std::shared_ptr<Schema> EngineSchema() {
  auto s = std::make_shared<Schema>();
  s->Enum("model", "point_mass", {"point_mass"}, "vehicle model")
      .Double("physics_hz", 250.0, 10.0, 10000.0, "physics rate inside each exchange step [Hz]")
      .Double("max_speed_mps", 15.0, 0.1, 50.0, "horizontal speed limit [m/s]")
      .Double("climb_mps", 2.5, 0.1, 20.0, "climb rate limit [m/s]")
      .Double("descent_mps", 1.5, 0.1, 20.0, "descent rate limit [m/s]")
      .Double("accel_mps2", 2.5, 0.1, 50.0, "acceleration limit [m/s^2]");
  return s;
}

std::shared_ptr<Schema> RadioSchema() {
  auto s = std::make_shared<Schema>();
  s->Enum("model", "ideal", {"ideal"}, "channel model")
      .Double("latency_ms", 1.0, 0.0, 1000.0, "ideal channel: delay from send to reception [ms]");
  return s;
}

std::shared_ptr<Schema> OutputsSchema() {
  auto s = std::make_shared<Schema>();
  s->Double("trajectory_rate_hz", 10.0, 0.0, 10000.0,
            "rows per UAV and second in trajectories.csv (0 = none; at most one per step)")
      .Bool("lcm_log", false, "record every bus message of the run in lcm.log");
  return s;
}

std::shared_ptr<Schema> HeartbeatParams() {
  auto s = std::make_shared<Schema>();
  s->Double("takeoff_altitude_m", 20.0, 1.0, 500.0, "altitude every UAV climbs to [m]")
      .Double("period_ms", 200.0, 1.0, 60000.0, "heartbeat broadcast period [ms]")
      .Int("payload_bytes", 64, 16, 1472, "heartbeat size [bytes]")
      .Double("hover_s", 30.0, 0.0, 1e6, "time at altitude before landing [s]");
  return s;
}

std::shared_ptr<Schema> PythonParams() {
  auto s = std::make_shared<Schema>();
  s->String("script", std::nullopt,
            "the agent module: a .py file (relative to the scenario file) or a dotted module name");
  Field args = MakeField("args", Kind::kAny, "free-form map handed to the script as `context.args`");
  args.default_value = YAML::Node(YAML::NodeType::Map);
  s->Add(std::move(args));
  return s;
}

std::shared_ptr<Schema> ModuleHeader(const std::string& module) {
  auto s = std::make_shared<Schema>();
  s->Enum("module", std::nullopt, KnownModules(), "algorithm module (program swarmsim-<module>)")
      .String("name", module, "participant name in logs and run.json (default: the module)");
  return s;
}

std::shared_ptr<Schema> ModuleSchema(const YAML::Node& entry) {
  std::string module;
  if (entry.IsMap() && entry["module"] && entry["module"].IsScalar()) module = entry["module"].Scalar();
  auto s = ModuleHeader(module);
  if (module == "heartbeat") {
    s->Map("params", HeartbeatParams(), "module parameters");
  } else if (module == "python") {
    s->Map("params", PythonParams(), "module parameters (run by `python -m swarmsim.module`)");
  } else {
    // The module itself is wrong (reported); its parameters cannot be checked.
    Field params = MakeField("params", Kind::kAny, "module parameters");
    params.default_value = YAML::Node(YAML::NodeType::Map);
    s->Add(std::move(params));
  }
  return s;
}

Schema MakeScenarioSchema() {
  Schema s;
  s.String("name", "", "scenario name, for humans")
      .Int("seed", 1, 0, 9.2e18, "seed of every random stream of the run")
      .Double("duration_s", 60.0, 0.001, 1e7, "simulated time to run [s]")
      .Map("cosim", CosimSchema(), "co-simulation lockstep")
      .Map("origin", OriginSchema(), "geodetic origin of the local ENU frame")
      .Map("uavs", UavsSchema(), "the swarm on the ground")
      .Map("engine", EngineSchema(), "physics")
      .Map("radio", RadioSchema(), "radio channel (netsim)")
      .Map("outputs", OutputsSchema(), "what the run writes");
  Field modules = MakeField("modules", Kind::kList, "algorithm modules, one participant each");
  modules.default_value = YAML::Node(YAML::NodeType::Sequence);
  modules.select = ModuleSchema;
  s.Add(std::move(modules));
  return s;
}

}  // namespace

std::vector<std::string> KnownModules() { return {"heartbeat", "python"}; }

std::shared_ptr<Schema> ModuleEntrySchema(const std::string& module) {
  YAML::Node entry;
  entry["module"] = module;
  return ModuleSchema(entry);
}

std::string ScenarioMarkdown() {
  std::string text =
      "# Scenario reference\n\n"
      "A scenario is a YAML file. Every key is optional unless marked required; `swarmsim validate`\n"
      "rejects unknown keys, wrong types and out-of-range values with `file:line: key: problem`, and\n"
      "`swarmsim run` writes the scenario with every default filled in to `scenario.resolved.yaml`.\n"
      "Units are in the key names (`_m`, `_s`, `_ms`, `_hz`, `_mps`, ...); positions are local ENU\n"
      "metres from the origin.\n\n"
      "This page is generated by `swarmsim schema` (a test checks that it is current).\n";
  text += SchemaTables(ScenarioSchema(), "");
  for (const std::string& module : KnownModules()) {
    text += "\n## Module `" + module + "`\n" + SchemaTables(*ModuleEntrySchema(module), "modules[] (module: " + module + ")");
  }
  return text;
}

const Schema& ScenarioSchema() {
  static const Schema schema = MakeScenarioSchema();
  return schema;
}

}  // namespace swarmsim::scenario
