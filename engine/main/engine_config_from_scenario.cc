#include "engine_config_from_scenario.h"

#include <cmath>
#include <numbers>

#include "ground_layout_from_scenario.h"
#include "swarmsim/netsim/geojson.h"

namespace swarmsim::engine {

namespace {

double Get(const YAML::Node& n, const char* key) { return n[key].as<double>(); }

std::vector<Building> LoadBuildings(const YAML::Node& world, const YAML::Node& origin) {
  const std::string path = world["buildings"].as<std::string>();
  if (path.empty()) return {};
  netsim::GeoJsonOptions options;
  options.wgs84 = world["buildings_wgs84"].as<bool>();
  options.origin_lat_deg = Get(origin, "lat_deg");
  options.origin_lon_deg = Get(origin, "lon_deg");
  options.level_height_m = Get(world, "level_height_m");
  std::vector<Building> buildings;
  for (const netsim::Building& b : netsim::LoadGeoJsonBuildings(path, options)) {
    Building out;
    for (const netsim::Vec2& p : b.footprint) out.footprint_m.push_back({p.x, p.y});
    out.height_m = b.height_m;
    buildings.push_back(std::move(out));
  }
  return buildings;
}

Fault FaultOf(const YAML::Node& f) {
  Fault fault;
  const std::string kind = f["kind"].as<std::string>();
  fault.type = kind == "motor_failure" ? FaultType::kMotorFailure
               : kind == "battery_depleted" ? FaultType::kBatteryDrain
                                            : FaultType::kGnssLoss;
  fault.motor = -1;
  fault.uav = f["uav"].as<int>();
  if (Get(f, "at_s") >= 0) {
    fault.trigger = FaultTrigger::kAtTime;
    fault.at_ns = std::llround(Get(f, "at_s") * 1e9);
  } else {
    fault.trigger = FaultTrigger::kNearWaypoint;
    fault.distance_m = Get(f, "near_waypoint_m");
    fault.goto_index = f["goto_index"].as<int>();
    fault.goto_module = f["goto_module"].as<std::string>();
  }
  return fault;
}

}  // namespace

EngineConfig EngineConfigFromScenario(const scenario::Scenario& scenario) {
  const YAML::Node e = scenario.resolved["engine"];
  EngineConfig c;
  c.physics_rate_hz = Get(e, "physics_hz");
  c.vehicles = {e["vehicle"].as<std::string>() == "hexa_x" ? HexaXParams() : IrisQuadXParams()};
  c.autopilot.max_horizontal_speed_m_s = Get(e, "max_speed_mps");
  c.autopilot.max_climb_rate_m_s = Get(e, "climb_mps");
  c.autopilot.max_descent_rate_m_s = Get(e, "descent_mps");
  c.autopilot.max_horizontal_accel_m_s2 = Get(e, "accel_mps2");
  c.autopilot.control_on_estimate = e["control_on_estimate"].as<bool>();
  const YAML::Node sensors = e["sensors"];
  c.sensors.gnss_sigma_horizontal_m = Get(sensors, "gnss_sigma_horizontal_m");
  c.sensors.gnss_sigma_vertical_m = Get(sensors, "gnss_sigma_vertical_m");
  c.sensors.gnss_time_constant_s = Get(sensors, "gnss_time_constant_s");
  c.sensors.baro_sigma_m = Get(sensors, "baro_sigma_m");
  c.sensors.velocity_sigma_m_s = Get(sensors, "velocity_sigma_mps");
  const YAML::Node wind = e["wind"];
  c.wind.mean_speed_m_s = Get(wind, "speed_mps");
  c.wind.from_direction_rad = Get(wind, "from_deg") * std::numbers::pi / 180.0;
  c.wind.turbulence_sigma_horizontal_m_s = Get(wind, "turbulence_sigma_horizontal_mps");
  c.wind.turbulence_sigma_vertical_m_s = Get(wind, "turbulence_sigma_vertical_mps");
  const YAML::Node battery = e["battery"];
  c.battery.capacity_ah = Get(battery, "capacity_ah");
  c.battery.series_cells = battery["series_cells"].as<int>();
  c.battery.initial_soc = Get(battery, "initial_soc");
  c.battery.cutoff_voltage_v = Get(battery, "cutoff_v");
  c.world.crash_speed_m_s = Get(e, "crash_speed_mps");
  c.world.near_miss_distance_m = Get(e, "near_miss_m");
  const YAML::Node world = scenario.resolved["world"];
  const std::string dem = world["dem"].as<std::string>();
  if (!dem.empty()) c.world.dem = LoadEsriAsciiGrid(dem);
  c.world.buildings = LoadBuildings(world, scenario.resolved["origin"]);
  for (const YAML::Node& f : scenario.resolved["faults"]) {
    const std::string kind = f["kind"].as<std::string>();
    if (kind != "radio_off" && kind != "radio_on") c.faults.push_back(FaultOf(f));
  }
  return c;
}

std::vector<UavSpec> UavSpecsFromScenario(const scenario::Scenario& scenario) {
  const YAML::Node modules = scenario.resolved["modules"];
  const std::string owner = modules.size() > 0 ? modules[0]["name"].as<std::string>() : "";
  std::vector<UavSpec> specs;
  for (const auto& p : GroundPositionsFromScenario(scenario)) {
    UavSpec spec;
    // z at or below the ground means "on the ground": the engine rests the UAV on the terrain.
    spec.position_m = Vec3{p[0], p[1], -1e6};
    spec.owner = owner;
    specs.push_back(spec);
  }
  return specs;
}

}  // namespace swarmsim::engine
