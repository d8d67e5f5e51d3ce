#include "swarmsim/scenario/scenario.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace swarmsim::scenario {

namespace {

// Cross-key checks that a per-key schema cannot express.
void CheckConsistency(const YAML::Node& root, const Scenario& s, std::vector<std::string>& errors) {
  const YAML::Node& modules = s.resolved["modules"];
  std::set<std::string> names;
  for (std::size_t i = 0; i < modules.size(); ++i) {
    const std::string name = modules[i]["name"].as<std::string>();
    if (name == "engine" || name == "netsim" || !names.insert(name).second) {
      const YAML::Node written = root["modules"][i];
      const YAML::Node at = written["name"] ? written["name"] : written;
      errors.push_back(s.path + ":" + std::to_string(at.Mark().line + 1) + ": modules[" +
                       std::to_string(i) + "].name: '" + name +
                       "' is already taken; give each module a unique name");
    }
  }
}

// Terrain following reads the scenario's DEM: it needs one.
void CheckTerrainFollowing(const YAML::Node& root, const Scenario& s, std::vector<std::string>& errors) {
  const YAML::Node& modules = s.resolved["modules"];
  for (std::size_t i = 0; i < modules.size(); ++i) {
    const YAML::Node tf = modules[i]["params"]["terrain_following"];
    if (!tf || !tf["enabled"].as<bool>() || !s.resolved["world"]["dem"].as<std::string>().empty()) continue;
    const YAML::Node at = root["modules"][i]["params"]["terrain_following"]["enabled"];
    errors.push_back(s.path + ":" + std::to_string(at.Mark().line + 1) + ": modules[" + std::to_string(i) +
                     "].params.terrain_following.enabled: needs a terrain: set world.dem");
  }
}

// A reconfiguration triggered by a bus command needs a module that can send one.
void CheckCommandTriggers(const YAML::Node& root, const Scenario& s,
                          std::vector<std::string>& errors) {
  const YAML::Node& modules = s.resolved["modules"];
  bool sender = false;
  for (const YAML::Node& m : modules) sender = sender || m["module"].as<std::string>() == "python";
  for (std::size_t i = 0; i < modules.size(); ++i) {
    const YAML::Node trigger = modules[i]["params"]["trigger"];
    if (sender || modules[i]["module"].as<std::string>() != "reconfig" ||
        trigger.as<std::string>() != "command")
      continue;
    const YAML::Node at = root["modules"][i]["params"]["trigger"];
    errors.push_back(s.path + ":" + std::to_string(at.Mark().line + 1) + ": modules[" +
                     std::to_string(i) +
                     "].params.trigger: 'command' needs a sender: add a module: python that calls "
                     "act.module_command (docs/python.md)");
  }
}

// Faults name existing UAVs and modules and exactly one trigger; radio faults fire at a time.
void CheckFaults(const YAML::Node& root, const Scenario& s, std::vector<std::string>& errors) {
  const YAML::Node& faults = s.resolved["faults"];
  std::set<std::string> modules;
  for (const YAML::Node& m : s.resolved["modules"]) modules.insert(m["name"].as<std::string>());
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const YAML::Node& f = faults[i];
    const YAML::Node written = root["faults"][i];
    auto fail = [&](const std::string& key, const std::string& problem) {
      const YAML::Node at = written[key] ? written[key] : written;
      errors.push_back(s.path + ":" + std::to_string(at.Mark().line + 1) + ": faults[" + std::to_string(i) +
                       "]." + key + ": " + problem);
    };
    if (f["uav"].as<int>() >= s.uav_count()) {
      fail("uav", "no UAV " + f["uav"].as<std::string>() + " (uavs.count is " + std::to_string(s.uav_count()) + ")");
    }
    const bool timed = f["at_s"].as<double>() >= 0, near = f["near_waypoint_m"].as<double>() >= 0;
    if (timed == near) fail("at_s", "give exactly one of at_s and near_waypoint_m");
    const std::string kind = f["kind"].as<std::string>();
    if (near && (kind == "radio_off" || kind == "radio_on")) {
      fail("near_waypoint_m", "radio faults take at_s only");
    }
    const std::string goto_module = f["goto_module"].as<std::string>();
    if (!goto_module.empty() && !modules.contains(goto_module)) {
      fail("goto_module", "no module named '" + goto_module + "' in modules");
    }
  }
}

Scenario Resolve(const YAML::Node& root, const std::string& path) {
  std::vector<std::string> errors;
  Scenario s{path, ScenarioSchema().Resolve(root, {path, ""}, errors)};
  if (errors.empty()) CheckConsistency(root, s, errors);
  if (errors.empty()) CheckFaults(root, s, errors);
  if (errors.empty()) CheckTerrainFollowing(root, s, errors);
  if (errors.empty()) CheckCommandTriggers(root, s, errors);
  if (!errors.empty()) throw ScenarioError(std::move(errors));
  return s;
}

std::string SyntaxError(const std::string& path, const YAML::Exception& e) {
  return path + ":" + std::to_string(e.mark.line + 1) + ": (syntax): " + e.msg;
}

}  // namespace

std::int64_t Scenario::duration_ns() const {
  return std::llround(resolved["duration_s"].as<double>() * 1e9);
}

std::int64_t Scenario::step_ns() const {
  return std::llround(resolved["cosim"]["step_ms"].as<double>() * 1e6);
}

Scenario Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError({path + ": cannot open the scenario file"});
  std::stringstream text;
  text << in.rdbuf();
  return LoadFromString(text.str(), path);
}

Scenario LoadFromString(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError({SyntaxError(path, e)});
  }
  return Resolve(root, path);
}

std::string ToYaml(const Scenario& scenario) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << scenario.resolved;
  return std::string(out.c_str()) + "\n";
}

std::vector<std::array<double, 3>> InitialPositions(const Scenario& scenario) {
  const YAML::Node& uavs = scenario.resolved["uavs"];
  const int n = uavs["count"].as<int>();
  const double d = uavs["spacing_m"].as<double>();
  const auto center = uavs["center_m"].as<std::array<double, 3>>();
  const std::string layout = uavs["layout"].as<std::string>();
  if (layout != "grid" && layout != "line") {
    throw std::invalid_argument(scenario.path + ": uavs.layout: " + layout +
                                " is computed by the engine (GroundPositionsFromScenario in "
                                "engine/main/ground_layout_from_scenario.h); this function "
                                "handles grid and line");
  }
  const bool line = layout == "line";
  const int columns = line ? n : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + columns - 1) / columns;
  std::vector<std::array<double, 3>> positions;
  positions.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int row = i / columns, col = i % columns;
    positions.push_back({center[0] + d * (col - 0.5 * (columns - 1)),
                         center[1] + d * (row - 0.5 * (rows - 1)), center[2]});
  }
  return positions;
}

}  // namespace swarmsim::scenario
