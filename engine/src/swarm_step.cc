// One physics tick of the swarm: sensors and wind, modes, control, contacts,
// ODE step, batteries, proximity. Fixed phase order, UAVs in index order.
#include <algorithm>
#include <cmath>

#include "swarm_impl.h"

namespace swarmsim::engine {

namespace {
std::uint32_t ContactKey(ObstacleKind kind, int other) {
  return (static_cast<std::uint32_t>(kind) << 24) | static_cast<std::uint32_t>(other + 1);
}
bool IsStaticKey(std::uint32_t key) {
  return (key >> 24) != static_cast<std::uint32_t>(ObstacleKind::kUav);
}
}  // namespace

void Swarm::Impl::Tick() {
  FireDueFaults();
  const int n = static_cast<int>(uavs.size());
  for (int i = 0; i < n; ++i) {
    Uav& u = uavs[i];
    if (ode->Enabled(i)) {
      const Vec3 before = u.truth.position_m;
      u.truth = ode->State(i);
      u.rate_body_rad_s = u.truth.attitude.conjugate() * u.truth.angular_rate_rad_s;
      u.metrics.distance_flown_m += (u.truth.position_m - before).norm();
    }
    UpdateSensorsAndWind(i, u);
  }
  for (int i = 0; i < n; ++i) UpdateMode(i, uavs[i]);
  FireDueFaults();  // a fault on arrival strikes in the tick the go-to completes
  for (int i = 0; i < n; ++i) ControlAndForces(i, uavs[i]);
  HandleContacts(ode->Collide());
  ode->Step(dt_s);
  t_ns += dt_ns;
  ++tick;
  if (tick % battery_every_ticks == 0) UpdateBatteries();
  if (tick % proximity_every_ticks == 0) UpdateProximity();
}

void Swarm::Impl::UpdateSensorsAndWind(int /*i*/, Uav& u) {
  const Vec3& p = u.truth.position_m;
  // Sensor errors: Gauss-Markov samples at the sensor rate, interpolated per tick.
  const int phase = static_cast<int>(tick % sensor_every_ticks);
  if (phase == 0) {
    u.gnss_prev_m = u.gnss_next_m;
    u.baro_prev_m = u.baro_next_m;
    u.vel_prev_m_s = u.vel_next_m_s;
    u.gnss_next_m.x() = SmoothGaussMarkovStep(gm_gnss_h, u.gnss_state[0], u.gnss_rng);
    u.gnss_next_m.y() = SmoothGaussMarkovStep(gm_gnss_h, u.gnss_state[1], u.gnss_rng);
    u.gnss_next_m.z() = SmoothGaussMarkovStep(gm_gnss_v, u.gnss_state[2], u.gnss_rng);
    u.baro_next_m = SmoothGaussMarkovStep(gm_baro, u.baro_state, u.baro_rng);
    for (int axis = 0; axis < 3; ++axis)
      u.vel_next_m_s[axis] = GaussMarkovStep(gm_vel, u.vel_next_m_s[axis], u.vel_rng);
  }
  const double f = static_cast<double>(phase) / sensor_every_ticks;
  u.gnss_error_m = u.gnss_prev_m + f * (u.gnss_next_m - u.gnss_prev_m);
  u.baro_error_m = u.baro_prev_m + f * (u.baro_next_m - u.baro_prev_m);
  u.velocity_error_m_s = u.vel_prev_m_s + f * (u.vel_next_m_s - u.vel_prev_m_s);
  if (u.gnss_fix) u.last_fix_m = p + u.gnss_error_m;
  u.est_position_m = Vec3(u.last_fix_m.x(), u.last_fix_m.y(), p.z() + u.baro_error_m);
  u.est_velocity_m_s = u.truth.velocity_m_s + u.velocity_error_m_s;
  // Turbulence: first-order Dryden form, correlation length L at airspeed V.
  if ((turb_sigma_h > 0.0 || turb_sigma_v > 0.0) && tick % wind_every_ticks == 0) {
    const double airspeed = std::max(1.0, (u.truth.velocity_m_s - mean_wind_m_s).norm());
    const double ah = std::exp(-airspeed * wind_dt_s / config.wind.length_horizontal_m);
    const double av = std::exp(-airspeed * wind_dt_s / config.wind.length_vertical_m);
    const double gh = turb_sigma_h * std::sqrt(1.0 - ah * ah);
    const double gv = turb_sigma_v * std::sqrt(1.0 - av * av);
    u.gust_m_s.x() = ah * u.gust_m_s.x() + gh * u.wind_rng.Normal();
    u.gust_m_s.y() = ah * u.gust_m_s.y() + gh * u.wind_rng.Normal();
    u.gust_m_s.z() = av * u.gust_m_s.z() + gv * u.wind_rng.Normal();
  }
}

void Swarm::Impl::ControlAndForces(int i, Uav& u) {
  const VehicleModel& vm = vehicles[u.vehicle];
  const RotorModel& rm = vm.rotors;
  double w_cmd[kMaxRotors] = {};
  if (u.armed && !u.failed) {
    if (u.landed || u.touched_down || u.mode == FlightMode::kIdle) {
      for (int r = 0; r < rm.count; ++r) w_cmd[r] = rm.w_idle;
    } else {
      const NavState nav = Nav(u);
      if (!u.ap.outer_valid || tick % vm.autopilot.outer_every_ticks == 0) {
        UpdateGuidance(vm.autopilot, nav, u.ap);
        UpdatePositionLoop(vm.autopilot, nav, u.ap);
      }
      const ControlOutput out = UpdateAttitudeLoop(vm.autopilot, nav, u.ap);
      Mix(rm, out.thrust_n, out.torque_body_nm, w_cmd);
    }
  }
  StepMotors(rm, w_cmd, u.rotor_state);
  double shaft_w = 0.0;
  if (ode->Enabled(i)) {
    const Vec3 v_air = u.truth.velocity_m_s - (mean_wind_m_s + u.gust_m_s);
    const RotorWrench wr =
        ComputeRotorWrench(rm, u.rotor_state, u.truth.attitude.conjugate() * v_air);
    const Vec3 drag = (-vm.autopilot.drag_quadratic_n_s2_m2 * v_air.norm()) * v_air;
    ode->AddForces(i, wr.force_body_n, wr.torque_body_nm, drag);
    shaft_w = wr.shaft_power_w;
  } else {
    for (int r = 0; r < rm.count; ++r)
      shaft_w += rm.km * rm.kf * std::pow(u.rotor_state.w_rad_s[r], 3);
  }
  if (u.failed) shaft_w = 0.0;
  u.electrical_power_w =
      u.failed ? 0.0 : shaft_w / vm.params.propulsion_efficiency + vm.params.avionics_power_w;
  u.energy_accum_j += u.electrical_power_w * dt_s;
}

void Swarm::Impl::HandleContacts(const std::vector<Contact>& contacts) {
  for (Uav& u : uavs) u.new_contacts.clear();
  const double crash = config.world.crash_speed_m_s;
  std::size_t k = 0;
  while (k < contacts.size()) {
    const Contact& c = contacts[k];
    std::size_t end = k + 1;
    while (end < contacts.size() && contacts[end].uav == c.uav && contacts[end].kind == c.kind &&
           contacts[end].other == c.other)
      ++end;
    const int a = c.uav;
    Uav& ua = uavs[a];
    const bool pair = c.kind == ObstacleKind::kUav;
    const std::uint32_t key = ContactKey(c.kind, c.other);
    ua.new_contacts.push_back(key);
    if (pair) uavs[c.other].new_contacts.push_back(ContactKey(ObstacleKind::kUav, a));
    const bool is_new = std::find(ua.contacts.begin(), ua.contacts.end(), key) == ua.contacts.end();
    if (is_new) {
      Vec3 v_rel = ua.truth.velocity_m_s;
      if (pair) v_rel -= uavs[c.other].truth.velocity_m_s;
      const double speed = std::max(0.0, -v_rel.dot(c.normal));
      const bool gentle = speed <= crash;
      // A touchdown is a gentle landing-mode contact with ground or a roof from above.
      constexpr double kMinUpNormal = 0.7;  // contact normal within ~45 deg of vertical
      if (!pair && ua.mode == FlightMode::kLand && !ua.failed && gentle &&
          c.normal.z() > kMinUpNormal) {
        if (ua.touched_down) {  // a small bounce before the auto-disarm: same touchdown
          k = end;
          continue;
        }
        Event e = MakeEvent(EventType::kTouchdown, a);
        e.obstacle = c.kind;
        e.obstacle_index = c.kind == ObstacleKind::kBuilding ? c.other : -1;
        e.speed_m_s = speed;
        Emit(e);
        ua.touched_down = true;
        ua.touchdown_timer_s = 0.0;
      } else {
        const int parties[2] = {a, pair ? c.other : -1};
        if (pair && !(ua.crashed && uavs[c.other].crashed)) ++totals.uav_collisions;
        for (int side = 0; side < (pair ? 2 : 1); ++side) {
          const int i = parties[side];
          Uav& u = uavs[i];
          if (u.crashed) continue;  // wreckage: no further events
          Event e = MakeEvent(EventType::kCollision, i);
          e.obstacle = c.kind;
          e.other_uav = pair ? parties[1 - side] : -1;
          e.obstacle_index = c.kind == ObstacleKind::kBuilding ? c.other : -1;
          e.speed_m_s = speed;
          ++u.metrics.collisions;
          Emit(e);
          if (!gentle) {
            Event x = e;
            x.type = EventType::kCrash;
            x.detail = "impact " + std::to_string(speed) + " m/s > crash_speed_m_s " +
                       std::to_string(crash);
            Emit(x);
            ++u.metrics.crashes;
            u.crashed = true;
            if (!u.failed) Fail(i, u, "crash");
          }
        }
      }
    }
    k = end;
  }
  const int n = static_cast<int>(uavs.size());
  for (int i = 0; i < n; ++i) {
    Uav& u = uavs[i];
    if (!ode->Enabled(i)) {
      // A resting body is not collided against static geometry: keep its static contacts.
      for (std::uint32_t key : u.contacts)
        if (IsStaticKey(key)) u.new_contacts.push_back(key);
    }
    std::sort(u.new_contacts.begin(), u.new_contacts.end());
    u.new_contacts.erase(std::unique(u.new_contacts.begin(), u.new_contacts.end()),
                         u.new_contacts.end());
    u.contacts.swap(u.new_contacts);
    u.in_terrain_contact = false;
    for (std::uint32_t key : u.contacts)
      if (IsStaticKey(key)) u.in_terrain_contact = true;
    // Wreckage and unpowered parked bodies come to rest: freeze them.
    if ((u.failed || (u.landed && !u.armed)) && u.in_terrain_contact && ode->Enabled(i) &&
        u.truth.velocity_m_s.norm() < 0.2 && u.truth.angular_rate_rad_s.norm() < 0.5) {
      ode->SetEnabled(i, false);
      u.truth = ode->State(i);
      u.landed = true;
    }
  }
}

void Swarm::Impl::UpdateBatteries() {
  const int n = static_cast<int>(uavs.size());
  // Load: the mean electrical power since the last update (energy-conserving).
  const double interval_s = battery_every_ticks * dt_s;
  for (int i = 0; i < n; ++i) {
    battery->SetLoadPowerW(i, uavs[i].energy_accum_j / interval_s);
    uavs[i].energy_accum_j = 0.0;
  }
  battery->Advance(static_cast<double>(t_ns) * 1e-9);
  const double cutoff = config.battery.cutoff_voltage_v;
  for (int i = 0; i < n; ++i) {
    Uav& u = uavs[i];
    if (u.failed) continue;
    const double soc = battery->Soc(i);
    const double v = battery->TerminalVoltage(i);
    if (soc <= 0.0 || v < cutoff) {
      Event e = MakeEvent(EventType::kBatteryDepleted, i);
      e.detail = "terminal " + std::to_string(v) + " V, SoC " + std::to_string(soc) + ", cut-off " +
                 std::to_string(cutoff) + " V";
      Emit(e);
      Fail(i, u, "battery depleted");
    }
  }
}

void Swarm::Impl::UpdateProximity() {
  const int n = static_cast<int>(uavs.size());
  prox_points.resize(static_cast<std::size_t>(n));
  prox_active.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    prox_points[i] = uavs[i].truth.position_m;
    prox_active[i] = 1;
  }
  grid.FindPairs(prox_points, prox_active, config.world.near_miss_distance_m, close_now);
  std::size_t j = 0;
  for (const ClosePair& p : close_now) {
    Uav& a = uavs[p.a];
    Uav& b = uavs[p.b];
    if (a.landed && b.landed) continue;  // parked side by side is not a near miss
    a.metrics.min_separation_m = std::min(a.metrics.min_separation_m, p.distance_m);
    b.metrics.min_separation_m = std::min(b.metrics.min_separation_m, p.distance_m);
    totals.min_separation_m = std::min(totals.min_separation_m, p.distance_m);
    while (j < close_prev.size() &&
           (close_prev[j].a < p.a || (close_prev[j].a == p.a && close_prev[j].b < p.b)))
      ++j;
    const bool was_close =
        j < close_prev.size() && close_prev[j].a == p.a && close_prev[j].b == p.b;
    if (!was_close) {
      ++a.metrics.near_misses;
      ++b.metrics.near_misses;
      ++totals.near_misses;
      Event e = MakeEvent(EventType::kNearMiss, p.a);
      e.other_uav = p.b;
      e.speed_m_s = 0.0;
      e.detail = "distance " + std::to_string(p.distance_m) + " m";
      Emit(e);
    }
  }
  close_prev.swap(close_now);
}

}  // namespace swarmsim::engine
