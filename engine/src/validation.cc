// Validation of EngineConfig and UavSpec at the edge: "key: problem; allowed ...".
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "swarm_impl.h"

namespace swarmsim::engine {
namespace {

class Checker {
 public:
  void Positive(const std::string& key, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) Fail(key, v, "must be > 0 and finite");
  }
  void NonNegative(const std::string& key, double v) {
    if (!(v >= 0.0) || !std::isfinite(v)) Fail(key, v, "must be >= 0 and finite");
  }
  void Range(const std::string& key, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) {
      std::ostringstream a;
      a << "allowed [" << lo << ", " << hi << "]";
      Fail(key, v, a.str());
    }
  }
  void Finite(const std::string& key, double v) {
    if (!std::isfinite(v)) Fail(key, v, "must be finite");
  }
  [[noreturn]] void Fail(const std::string& key, double v, const std::string& allowed) {
    std::ostringstream m;
    m << key << ": " << v << " is invalid; " << allowed;
    throw std::invalid_argument(m.str());
  }
};

}  // namespace

void ValidateConfig(const EngineConfig& c, const std::vector<UavSpec>& specs) {
  Checker k;
  k.Range("engine.physics_rate_hz", c.physics_rate_hz, 1.0, 10000.0);
  k.Positive("engine.gravity_m_s2", c.gravity_m_s2);
  k.NonNegative("engine.air_density_kg_m3", c.air_density_kg_m3);
  k.Range("engine.ode_iterations", c.ode_iterations, 1, 1000);
  if (c.vehicles.empty())
    throw std::invalid_argument("engine.vehicles: empty; need at least one airframe");
  for (std::size_t i = 0; i < c.vehicles.size(); ++i) {
    const auto& v = c.vehicles[i];
    const std::string p = "engine.vehicles[" + std::to_string(i) + "].";
    k.Positive(p + "mass_kg", v.mass_kg);
    k.Positive(p + "inertia_kg_m2.x", v.inertia_kg_m2.x());
    k.Positive(p + "inertia_kg_m2.y", v.inertia_kg_m2.y());
    k.Positive(p + "inertia_kg_m2.z", v.inertia_kg_m2.z());
    k.Range(p + "rotors (count)", static_cast<double>(v.rotors.size()), 4, kMaxRotors);
    k.Positive(p + "thrust_coefficient_n_s2", v.thrust_coefficient_n_s2);
    k.Positive(p + "moment_constant_m", v.moment_constant_m);
    k.Positive(p + "max_rotor_speed_rad_s", v.max_rotor_speed_rad_s);
    k.Range(p + "idle_rotor_speed_rad_s", v.idle_rotor_speed_rad_s, 0.0,
            0.5 * v.max_rotor_speed_rad_s);
    k.Positive(p + "motor_time_constant_up_s", v.motor_time_constant_up_s);
    k.Positive(p + "motor_time_constant_down_s", v.motor_time_constant_down_s);
    k.NonNegative(p + "rotor_drag_coefficient_n_s_m", v.rotor_drag_coefficient_n_s_m);
    k.NonNegative(p + "body_drag_area_m2", v.body_drag_area_m2);
    k.Positive(p + "collision_radius_m", v.collision_radius_m);
    k.Range(p + "propulsion_efficiency", v.propulsion_efficiency, 0.01, 1.0);
    k.NonNegative(p + "avionics_power_w", v.avionics_power_w);
    const double hover_w =
        std::sqrt(v.mass_kg * c.gravity_m_s2 / (v.rotors.size() * v.thrust_coefficient_n_s2));
    if (hover_w > 0.9 * v.max_rotor_speed_rad_s)
      k.Fail(p + "max_rotor_speed_rad_s", v.max_rotor_speed_rad_s,
             "must exceed hover speed / 0.9 = " + std::to_string(hover_w / 0.9));
  }
  const auto& a = c.autopilot;
  k.Range("engine.autopilot.max_horizontal_speed_m_s", a.max_horizontal_speed_m_s, 0.1, 30.0);
  k.Positive("engine.autopilot.max_climb_rate_m_s", a.max_climb_rate_m_s);
  k.Positive("engine.autopilot.max_descent_rate_m_s", a.max_descent_rate_m_s);
  k.Positive("engine.autopilot.max_horizontal_accel_m_s2", a.max_horizontal_accel_m_s2);
  k.Positive("engine.autopilot.max_vertical_accel_m_s2", a.max_vertical_accel_m_s2);
  k.Range("engine.autopilot.max_tilt_rad", a.max_tilt_rad, 0.05, 1.2);
  k.Positive("engine.autopilot.waypoint_radius_m", a.waypoint_radius_m);
  k.Positive("engine.autopilot.land_final_speed_m_s", a.land_final_speed_m_s);
  k.NonNegative("engine.autopilot.disarm_delay_s", a.disarm_delay_s);
  const auto& s = c.sensors;
  k.NonNegative("engine.sensors.gnss_sigma_horizontal_m", s.gnss_sigma_horizontal_m);
  k.NonNegative("engine.sensors.gnss_sigma_vertical_m", s.gnss_sigma_vertical_m);
  k.Positive("engine.sensors.gnss_time_constant_s", s.gnss_time_constant_s);
  k.NonNegative("engine.sensors.baro_sigma_m", s.baro_sigma_m);
  k.NonNegative("engine.sensors.smoothing_time_constant_s", s.smoothing_time_constant_s);
  k.Positive("engine.sensors.baro_time_constant_s", s.baro_time_constant_s);
  k.NonNegative("engine.sensors.velocity_sigma_m_s", s.velocity_sigma_m_s);
  k.Positive("engine.sensors.velocity_time_constant_s", s.velocity_time_constant_s);
  k.NonNegative("engine.wind.mean_speed_m_s", c.wind.mean_speed_m_s);
  k.Finite("engine.wind.from_direction_rad", c.wind.from_direction_rad);
  k.Positive("engine.wind.length_horizontal_m", c.wind.length_horizontal_m);
  k.Positive("engine.wind.length_vertical_m", c.wind.length_vertical_m);
  const auto& b = c.battery;
  k.Positive("engine.battery.capacity_ah", b.capacity_ah);
  k.Range("engine.battery.series_cells", b.series_cells, 1, 24);
  k.Positive("engine.battery.r0_ohm", b.r0_ohm);
  k.Positive("engine.battery.r1_ohm", b.r1_ohm);
  k.Positive("engine.battery.c1_farad", b.c1_farad);
  k.Range("engine.battery.initial_soc", b.initial_soc, 0.0, 1.0);
  k.NonNegative("engine.battery.cutoff_voltage_v", b.cutoff_voltage_v);
  if (!b.ocv_table_v_per_cell.empty() && b.ocv_table_v_per_cell.size() < 2)
    throw std::invalid_argument(
        "engine.battery.ocv_table_v_per_cell: 1 entry; allowed empty (default) or >= 2");
  const auto& w = c.world;
  k.Positive("engine.world.crash_speed_m_s", w.crash_speed_m_s);
  k.Positive("engine.world.near_miss_distance_m", w.near_miss_distance_m);
  k.Range("engine.world.proximity_rate_hz", w.proximity_rate_hz, 0.01, c.physics_rate_hz);
  k.NonNegative("engine.world.contact_friction", w.contact_friction);
  k.NonNegative("engine.world.contact_rolling_m", w.contact_rolling_m);
  k.Range("engine.world.contact_bounce", w.contact_bounce, 0.0, 1.0);
  if (w.dem.ncols != 0) {
    if (w.dem.ncols < 2 || w.dem.nrows < 2 ||
        w.dem.heights_m.size() != static_cast<std::size_t>(w.dem.ncols) * w.dem.nrows)
      throw std::invalid_argument(
          "engine.world.dem: heights must hold ncols*nrows samples, ncols, nrows >= 2");
    k.Positive("engine.world.dem.cell_size_m", w.dem.cell_size_m);
  }
  for (std::size_t i = 0; i < w.buildings.size(); ++i) {
    const std::string p = "engine.world.buildings[" + std::to_string(i) + "].";
    k.Range(p + "footprint_m (vertices)", static_cast<double>(w.buildings[i].footprint_m.size()), 3,
            1e6);
    k.Positive(p + "height_m", w.buildings[i].height_m);
  }
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::string p = "uavs[" + std::to_string(i) + "].";
    k.Finite(p + "position_m.x", specs[i].position_m.x());
    k.Finite(p + "position_m.y", specs[i].position_m.y());
    k.Finite(p + "position_m.z", specs[i].position_m.z());
    k.Range(p + "vehicle", specs[i].vehicle, 0, static_cast<double>(c.vehicles.size()) - 1);
  }
  for (std::size_t i = 0; i < c.faults.size(); ++i) {
    const std::string p = "engine.faults[" + std::to_string(i) + "].";
    const auto& f = c.faults[i];
    k.Range(p + "uav", f.uav, 0, static_cast<double>(specs.size()) - 1);
    k.NonNegative(p + "distance_m", f.distance_m);
    k.Range(p + "at_ns", static_cast<double>(f.at_ns), 0, 9.2e18);
    const int nrot = static_cast<int>(c.vehicles[specs[f.uav].vehicle].rotors.size());
    k.Range(p + "motor", f.motor, -1, nrot - 1);
  }
}

}  // namespace swarmsim::engine
