// The scenario's `engine:` section.
#include "swarmsim/engine/scenario_section.h"

#include <array>

#include "swarmsim/camera/camera_params.h"

namespace swarmsim::engine {

namespace {

using params::Schema;

std::shared_ptr<Schema> SensorsSchema() {
  auto s = std::make_shared<Schema>();
  s->Double("gnss_sigma_horizontal_m", 1.5, 0.0, 100.0, "GNSS error std per horizontal axis [m]")
      .Double("gnss_sigma_vertical_m", 3.0, 0.0, 100.0, "GNSS altitude error std [m]")
      .Double("gnss_time_constant_s", 30.0, 0.01, 1e5, "correlation time of the GNSS error [s]")
      .Double("baro_sigma_m", 0.5, 0.0, 100.0, "barometric altitude error std [m]")
      .Double("velocity_sigma_mps", 0.05, 0.0, 10.0, "velocity estimate error std per axis [m/s]");
  return s;
}

std::shared_ptr<Schema> WindSchema() {
  auto s = std::make_shared<Schema>();
  s->Double("speed_mps", 0.0, 0.0, 40.0, "mean wind speed [m/s]")
      .Double("from_deg", 0.0, 0.0, 360.0,
              "direction the wind blows from, clockwise from north [deg]")
      .Double(
          "turbulence_sigma_horizontal_mps", -1.0, -1.0, 20.0,
          "turbulence std per horizontal axis [m/s]; -1 = MIL-F-8785C low altitude (0.19 x mean)")
      .Double("turbulence_sigma_vertical_mps", -1.0, -1.0, 20.0,
              "vertical turbulence std [m/s]; -1 = 0.1 x mean");
  return s;
}

std::shared_ptr<Schema> BatterySchema() {
  auto s = std::make_shared<Schema>();
  s->Double("capacity_ah", 5.1, 0.01, 1000.0, "pack capacity [Ah] (Iris 3S 5100 mAh)")
      .Int("series_cells", 3, 1, 24, "cells in series")
      .Double("initial_soc", 1.0, 0.0, 1.0, "state of charge at the start [0, 1]")
      .Double("cutoff_v", 9.0, 0.0, 100.0, "terminal voltage below which the motors stop [V]");
  return s;
}

std::shared_ptr<Schema> EngineSchema() {
  auto s = std::make_shared<Schema>();
  s->Enum("vehicle", "quad_x", {"quad_x", "hexa_x"},
          "airframe: quad_x (1.5 kg Iris) or hexa_x (thesis hexacopter); docs/engine.md")
      .Double("physics_hz", 250.0, 10.0, 10000.0, "physics rate inside each exchange step [Hz]")
      .Double("max_speed_mps", 15.0, 0.1, 30.0, "horizontal speed limit [m/s]")
      .Double("climb_mps", 2.5, 0.1, 10.0, "climb rate limit [m/s]")
      .Double("descent_mps", 1.5, 0.1, 10.0, "descent rate limit [m/s]")
      .Double("accel_mps2", 2.5, 0.1, 10.0, "horizontal acceleration limit [m/s^2]")
      .Bool("control_on_estimate", true,
            "autopilots fly on the GNSS/baro estimate (false: on truth)")
      .Double("crash_speed_mps", 3.0, 0.1, 100.0,
              "impact speed above which a contact is a crash [m/s]")
      .Double("near_miss_m", 5.0, 0.0, 1000.0, "pairs closer than this count as near misses [m]")
      .Map("sensors", SensorsSchema(), "GNSS, barometer and velocity errors")
      .Map("wind", WindSchema(), "mean wind and turbulence")
      .Map("battery", BatterySchema(), "battery pack of every UAV")
      .Map("camera", camera::CameraTable().schema(),
           "downward camera of every UAV (vision landing, docs/landing.md)");
  return s;
}

}  // namespace

std::shared_ptr<const params::Schema> EngineSectionSchema() {
  static const std::shared_ptr<const params::Schema> schema = EngineSchema();
  return schema;
}

}  // namespace swarmsim::engine
