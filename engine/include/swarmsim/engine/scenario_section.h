// The scenario's `engine:` section declared once: EngineTable() lists its keys with
// the members of the engine's parameter structs they set, so that their defaults
// (autopilot_params.h, sensor_params.h, wind_params.h, battery_params.h,
// world_params.h, camera_params.h) are the section's. Light: the plain parameter
// structs, not the simulator (the scenario catalogue links it).
#pragma once

#include "swarmsim/camera/camera_params.h"
#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/params.h"
#include "swarmsim/engine/autopilot_params.h"
#include "swarmsim/engine/battery_params.h"
#include "swarmsim/engine/sensor_params.h"
#include "swarmsim/engine/vehicle_params.h"
#include "swarmsim/engine/wind_params.h"
#include "swarmsim/engine/world_params.h"

namespace swarmsim::engine {

/// The airframe presets a scenario chooses from (`engine.vehicle`).
enum class Airframe {
  kQuadX,  ///< the 1.5 kg Iris (IrisQuadXParams)
  kHexaX,  ///< the thesis's hexacopter (HexaXParams)
};

/// Names of Airframe: "quad_x", "hexa_x".
const EnumTable<Airframe>& AirframeNames();

/// `engine.wind`: the wind with its direction in degrees, as a scenario writes it.
struct WindSection {
  WindParams wind;        ///< speed and turbulence (its from_direction_rad comes from from_deg)
  double from_deg = 0.0;  ///< direction the wind blows from, clockwise from north [deg]
};

/// The scenario's `engine:` section.
struct EngineSection {
  Airframe vehicle = Airframe::kQuadX;  ///< airframe of every UAV
  double physics_hz = 250.0;            ///< physics rate inside each exchange step [Hz]
  AutopilotParams autopilot;            ///< speed and acceleration limits
  WorldParams world;                    ///< crash speed and near-miss distance (no terrain)
  SensorParams sensors;                 ///< GNSS, barometer and velocity errors
  WindSection wind;                     ///< mean wind and turbulence
  BatteryParams battery;                ///< battery pack of every UAV
  camera::CameraSection camera;         ///< downward camera of every UAV
};

/// The declaration of `engine:`, bound to EngineSection.
const params::Table<EngineSection>& EngineTable();

/// The preset of `airframe` (IrisQuadXParams or HexaXParams).
VehicleParams AirframeParams(Airframe airframe);

}  // namespace swarmsim::engine
