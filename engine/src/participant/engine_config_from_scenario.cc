#include "engine_config_from_scenario.h"

#include <cmath>
#include <numbers>

#include "swarmsim/scenario/run_params.h"
#include "swarmsim/world/world.h"

namespace swarmsim::engine {

namespace {

double Get(const YAML::Node& n, const char* key) { return n[key].as<double>(); }

Fault FaultOf(const scenario::FaultParams& f) {
  Fault fault;
  fault.type = f.kind == scenario::FaultKind::kMotorFailure      ? FaultType::kMotorFailure
               : f.kind == scenario::FaultKind::kBatteryDepleted ? FaultType::kBatteryDrain
                                                                 : FaultType::kGnssLoss;
  fault.motor = -1;
  fault.uav = f.uav;
  if (f.at_s >= 0) {
    fault.trigger = FaultTrigger::kAtTime;
    fault.at_ns = SecondsToNs(f.at_s);
  } else {
    fault.trigger = FaultTrigger::kNearWaypoint;
    fault.distance_m = f.near_waypoint_m;
    fault.goto_index = f.goto_index;
    fault.goto_module = f.goto_module;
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
  world::World w = world::LoadWorld(world::WorldTable().Bind(scenario.resolved["world"]),
                                    world::OriginTable().Bind(scenario.resolved["origin"]));
  c.world.dem = std::move(w.dem);
  c.world.buildings = std::move(w.buildings);
  for (const scenario::FaultParams& f : scenario::FaultsOf(scenario)) {
    if (!scenario::IsRadioFault(f.kind)) c.faults.push_back(FaultOf(f));
  }
  return c;
}

std::vector<UavSpec> UavSpecsFromScenario(const scenario::Scenario& scenario) {
  const YAML::Node modules = scenario.resolved["modules"];
  const std::string owner = modules.size() > 0 ? modules[0]["name"].as<std::string>() : "";
  std::vector<UavSpec> specs;
  for (const Vec3& p : scenario.initial_positions()) {
    UavSpec spec;
    // z at or below the ground means "on the ground": the engine rests the UAV on the terrain.
    spec.position_m = Vec3(p.x(), p.y(), -1e6);
    spec.owner = owner;
    specs.push_back(spec);
  }
  return specs;
}

}  // namespace swarmsim::engine
