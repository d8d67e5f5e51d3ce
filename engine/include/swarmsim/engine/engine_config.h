// Everything the engine needs besides the UAV list and the seed.
#pragma once

#include <string>
#include <vector>

#include "swarmsim/engine/autopilot_params.h"
#include "swarmsim/engine/battery_params.h"
#include "swarmsim/engine/fault.h"
#include "swarmsim/engine/sensor_params.h"
#include "swarmsim/engine/vehicle_params.h"
#include "swarmsim/engine/wind_params.h"
#include "swarmsim/engine/world_params.h"

namespace swarmsim::engine {

// Engine configuration (scenario key `engine.*`). Validated by the Swarm
// constructor, which throws std::invalid_argument "key: problem, allowed".
struct EngineConfig {
  double physics_rate_hz = 250.0;    // fixed physics rate (scenario `engine.physics_hz`)
  double gravity_m_s2 = 9.80665;     // standard gravity
  double air_density_kg_m3 = 1.225;  // ISA sea level
  int ode_iterations = 10;           // dWorldQuickStep iterations (contacts only)
  std::vector<VehicleParams> vehicles{
      IrisQuadXParams()};     // airframe types, UavSpec::vehicle indexes it
  AutopilotParams autopilot;  // shared by every UAV
  SensorParams sensors;       // GNSS / baro / velocity error
  WindParams wind;            // mean wind + turbulence
  BatteryParams battery;      // one pack per UAV
  WorldParams world;          // terrain, buildings, contact rules
  std::vector<Fault> faults;  // scheduled faults
};

// Initial conditions and ownership of one UAV.
struct UavSpec {
  Vec3 position_m =
      Vec3::Zero();      // ENU start; z at or below ground+radius = on the ground, else hovering
  double yaw_rad = 0.0;  // initial heading, rad (ENU, CCW from +x)
  std::string owner;     // module that may command it initially
  int vehicle = 0;       // index into EngineConfig::vehicles
};

}  // namespace swarmsim::engine
