// The declaration of the scenario's `engine:` section.
#include "swarmsim/engine/scenario_section.h"

namespace swarmsim::engine {

const EnumTable<Airframe>& AirframeNames() {
  static const EnumTable<Airframe> table{{Airframe::kQuadX, "quad_x"},
                                         {Airframe::kHexaX, "hexa_x"}};
  return table;
}

namespace {

params::Table<SensorParams> SensorsTable() {
  using S = SensorParams;
  return params::Table<S>()
      .Number("gnss_sigma_horizontal_m", &S::gnss_sigma_horizontal_m, 0.0, 100.0,
              "GNSS error std per horizontal axis [m]")
      .Number("gnss_sigma_vertical_m", &S::gnss_sigma_vertical_m, 0.0, 100.0,
              "GNSS altitude error std [m]")
      .Number("gnss_time_constant_s", &S::gnss_time_constant_s, 0.01, 1e5,
              "correlation time of the GNSS error [s]")
      .Number("baro_sigma_m", &S::baro_sigma_m, 0.0, 100.0, "barometric altitude error std [m]")
      .Number("velocity_sigma_mps", &S::velocity_sigma_m_s, 0.0, 10.0,
              "velocity estimate error std per axis [m/s]");
}

params::Table<WindSection> WindTable() {
  using W = WindSection;
  const auto wind = params::Inside(&W::wind);
  return params::Table<W>()
      .Number("speed_mps", wind(&WindParams::mean_speed_m_s), 0.0, 40.0, "mean wind speed [m/s]")
      .Number("from_deg", &W::from_deg, 0.0, 360.0,
              "direction the wind blows from, clockwise from north [deg]")
      .Number(
          "turbulence_sigma_horizontal_mps", wind(&WindParams::turbulence_sigma_horizontal_m_s),
          -1.0, 20.0,
          "turbulence std per horizontal axis [m/s]; -1 = MIL-F-8785C low altitude (0.19 x mean)")
      .Number("turbulence_sigma_vertical_mps", wind(&WindParams::turbulence_sigma_vertical_m_s),
              -1.0, 20.0, "vertical turbulence std [m/s]; -1 = 0.1 x mean");
}

params::Table<BatteryParams> BatteryTable() {
  using B = BatteryParams;
  return params::Table<B>()
      .Number("capacity_ah", &B::capacity_ah, 0.01, 1000.0, "pack capacity [Ah] (Iris 3S 5100 mAh)")
      .Integer("series_cells", &B::series_cells, 1, 24, "cells in series")
      .Number("initial_soc", &B::initial_soc, 0.0, 1.0, "state of charge at the start [0, 1]")
      .Number("cutoff_v", &B::cutoff_voltage_v, 0.0, 100.0,
              "terminal voltage below which the motors stop [V]");
}

}  // namespace

const params::Table<EngineSection>& EngineTable() {
  using E = EngineSection;
  using A = AutopilotParams;
  const auto autopilot = params::Inside(&E::autopilot);
  const auto world = params::Inside(&E::world);
  static const auto table =
      params::Table<E>()
          .Choice("vehicle", &E::vehicle, AirframeNames(),
                  "airframe: quad_x (1.5 kg Iris) or hexa_x (thesis hexacopter); docs/engine.md")
          .Number("physics_hz", &E::physics_hz, 10.0, 10000.0,
                  "physics rate inside each exchange step [Hz]")
          .Number("max_speed_mps", autopilot(&A::max_horizontal_speed_m_s), 0.1, 30.0,
                  "horizontal speed limit [m/s]")
          .Number("climb_mps", autopilot(&A::max_climb_rate_m_s), 0.1, 10.0,
                  "climb rate limit [m/s]")
          .Number("descent_mps", autopilot(&A::max_descent_rate_m_s), 0.1, 10.0,
                  "descent rate limit [m/s]")
          .Number("accel_mps2", autopilot(&A::max_horizontal_accel_m_s2), 0.1, 10.0,
                  "horizontal acceleration limit [m/s^2]")
          .Flag("control_on_estimate", autopilot(&A::control_on_estimate),
                "autopilots fly on the GNSS/baro estimate (false: on truth)")
          .Number("crash_speed_mps", world(&WorldParams::crash_speed_m_s), 0.1, 100.0,
                  "impact speed above which a contact is a crash [m/s]")
          .Number("near_miss_m", world(&WorldParams::near_miss_distance_m), 0.0, 1000.0,
                  "pairs closer than this count as near misses [m]")
          .Section("sensors", &E::sensors, SensorsTable(), "GNSS, barometer and velocity errors")
          .Section("wind", &E::wind, WindTable(), "mean wind and turbulence")
          .Section("battery", &E::battery, BatteryTable(), "battery pack of every UAV")
          .Section("camera", &E::camera, camera::CameraTable(),
                   "downward camera of every UAV (vision landing, docs/landing.md)");
  return table;
}

VehicleParams AirframeParams(Airframe airframe) {
  return airframe == Airframe::kHexaX ? HexaXParams() : IrisQuadXParams();
}

}  // namespace swarmsim::engine
