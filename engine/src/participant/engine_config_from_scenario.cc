#include "engine_config_from_scenario.h"

#include <cmath>
#include <numbers>

#include "swarmsim/engine/scenario_section.h"
#include "swarmsim/scenario/run_params.h"
#include "swarmsim/world/world.h"

namespace swarmsim::engine {

namespace {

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
  const EngineSection e = EngineTable().Bind(scenario.resolved["engine"]);
  EngineConfig c;
  c.physics_rate_hz = e.physics_hz;
  c.vehicles = {AirframeParams(e.vehicle)};
  c.autopilot = e.autopilot;
  c.sensors = e.sensors;
  c.wind = e.wind.wind;
  c.wind.from_direction_rad = e.wind.from_deg * std::numbers::pi / 180.0;
  c.battery = e.battery;
  c.world = e.world;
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
