// Guidance and cascade control of one multirotor.
#include "autopilot.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::engine {

AutopilotModel MakeAutopilotModel(const AutopilotParams& p, const VehicleParams& v, double dt_s,
                                  int outer_every_ticks, double gravity_m_s2,
                                  double air_density_kg_m3) {
  AutopilotModel m;
  m.p = p;
  m.dt_s = dt_s;
  m.outer_every_ticks = outer_every_ticks;
  m.outer_dt_s = dt_s * outer_every_ticks;
  m.mass_kg = v.mass_kg;
  m.gravity_m_s2 = gravity_m_s2;
  m.inertia_kg_m2 = v.inertia_kg_m2;
  const double n = static_cast<double>(v.rotors.size());
  const double w_hover = std::sqrt(v.mass_kg * gravity_m_s2 / (n * v.thrust_coefficient_n_s2));
  m.drag_quadratic_n_s2_m2 = 0.5 * air_density_kg_m3 * v.body_drag_area_m2;
  m.drag_linear_n_s_m = v.rotor_drag_coefficient_n_s_m * n * w_hover;
  m.tan_max_tilt = std::tan(p.max_tilt_rad);
  m.max_thrust_n =
      n * v.thrust_coefficient_n_s2 * v.max_rotor_speed_rad_s * v.max_rotor_speed_rad_s;
  return m;
}

void ResetCarrot(const NavState& nav, AutopilotState& s) {
  s.sp = {nav.position_m, Vec3::Zero(), Vec3::Zero()};
  s.kind = GuidanceKind::kVelocity;
  s.v_target_m_s.setZero();
  s.outer_valid = false;
}

void StartPath(const AutopilotModel& m, const Vec3& target, double speed, AutopilotState& s) {
  const Vec3 d = target - s.sp.p_m;
  const double len = d.norm();
  s.kind = GuidanceKind::kPath;
  s.path_start_m = s.sp.p_m;
  s.path_length_m = len;
  s.path_s_m = 0.0;
  s.path_dir = len > 1e-9 ? Vec3((1.0 / len) * d) : Vec3::Zero();
  const double h = NormXy(s.path_dir), vz = s.path_dir.z();
  double v = speed, a = 1e9;
  if (h > 1e-9) {
    v = std::min(v, m.p.max_horizontal_speed_m_s / h);
    a = std::min(a, m.p.max_horizontal_accel_m_s2 / h);
  }
  if (vz > 1e-9) v = std::min(v, m.p.max_climb_rate_m_s / vz);
  if (vz < -1e-9) v = std::min(v, m.p.max_descent_rate_m_s / -vz);
  if (std::fabs(vz) > 1e-9) a = std::min(a, m.p.max_vertical_accel_m_s2 / std::fabs(vz));
  s.path_speed_m_s = v;
  s.path_accel_m_s2 = a;
  s.path_sdot_m_s = std::clamp(s.sp.v_m_s.dot(s.path_dir), 0.0, v);
  s.outer_valid = false;
}

void StartVelocity(const Vec3& v_target, AutopilotState& s) {
  if (s.kind != GuidanceKind::kVelocity) s.outer_valid = false;
  s.kind = GuidanceKind::kVelocity;
  s.v_target_m_s = v_target;
}

bool PathDone(const AutopilotState& s) {
  return s.kind == GuidanceKind::kPath && s.path_s_m >= s.path_length_m;
}

void UpdateGuidance(const AutopilotModel& m, const NavState& nav, AutopilotState& s) {
  const double dt = m.outer_dt_s;
  const Vec3 lead = s.sp.p_m - nav.position_m;
  const bool beyond_leash = NormXy(lead) > m.p.leash_xy_m || std::fabs(lead.z()) > m.p.leash_z_m;
  if (s.kind == GuidanceKind::kPath) {
    const double a = s.path_accel_m_s2;
    const double rem = std::max(0.0, s.path_length_m - s.path_s_m);
    const double sdot0 = s.path_sdot_m_s;
    // Largest speed after this step from which braking at `a` stops exactly at
    // the end (trapezoidal integration): v^2/(2a) = rem - (sdot0 + v) dt / 2.
    const double half = 0.5 * a * dt;
    const double arg = rem - 0.5 * sdot0 * dt;
    const double v_stop = arg > 0.0 ? std::sqrt(half * half + 2.0 * a * arg) - half : 0.0;
    double sdot = std::min({sdot0 + a * dt, s.path_speed_m_s, v_stop});
    if (beyond_leash) sdot = std::min(sdot, std::max(0.0, sdot0 - a * dt));  // wait for the vehicle
    double snew = s.path_s_m + 0.5 * (sdot0 + sdot) * dt;
    if (snew >= s.path_length_m - 1e-9 || (sdot == 0.0 && !beyond_leash)) {
      snew = s.path_length_m;
      sdot = 0.0;
    }
    const double acc = (sdot - sdot0) / dt;
    s.path_s_m = snew;
    s.path_sdot_m_s = sdot;
    s.sp.p_m = s.path_start_m + snew * s.path_dir;
    s.sp.v_m_s = sdot * s.path_dir;
    s.sp.a_m_s2 = acc * s.path_dir;
  } else {
    Vec3 dv = LimitXy(s.v_target_m_s - s.sp.v_m_s, m.p.max_horizontal_accel_m_s2 * dt);
    dv.z() =
        std::clamp(dv.z(), -m.p.max_vertical_accel_m_s2 * dt, m.p.max_vertical_accel_m_s2 * dt);
    s.sp.a_m_s2 = (1.0 / dt) * dv;
    s.sp.v_m_s += dv;
    s.sp.p_m += dt * s.sp.v_m_s;
    // Leash: the carrot never runs further ahead than the vehicle can follow.
    Vec3 l = LimitXy(s.sp.p_m - nav.position_m, m.p.leash_xy_m);
    l.z() = std::clamp(l.z(), -m.p.leash_z_m, m.p.leash_z_m);
    s.sp.p_m = nav.position_m + l;
  }
  if (!nav.position_valid) s.sp.p_m.head<2>() = nav.position_m.head<2>();
}

void UpdatePositionLoop(const AutopilotModel& m, const NavState& nav, AutopilotState& s) {
  const auto& p = m.p;
  const double dt = m.outer_dt_s;
  if (nav.on_ground) s.vel_integrator_m_s2.setZero();
  // Position -> velocity.
  Vec3 ep = s.sp.p_m - nav.position_m;
  if (!nav.position_valid) ep.head<2>().setZero();
  const Vec3 kp(p.pos_xy_p_1_s, p.pos_xy_p_1_s, p.pos_z_p_1_s);
  Vec3 vcmd = LimitXy(s.sp.v_m_s + kp.cwiseProduct(ep), p.max_horizontal_speed_m_s);
  vcmd.z() = std::clamp(vcmd.z(), -p.max_descent_rate_m_s, p.max_climb_rate_m_s);
  // Velocity -> acceleration, with still-air drag feed-forward.
  const Vec3 ev = vcmd - nav.velocity_m_s;
  const Vec3& vs = s.sp.v_m_s;
  const Vec3 drag =
      m.drag_quadratic_n_s2_m2 * vs.norm() * vs + m.drag_linear_n_s_m * Vec3(vs.x(), vs.y(), 0.0);
  const Vec3 kv(p.vel_xy_p_1_s, p.vel_xy_p_1_s, p.vel_z_p_1_s);
  const Vec3 acc = s.sp.a_m_s2 + (p.drag_feedforward / m.mass_kg) * drag + kv.cwiseProduct(ev) +
                   s.vel_integrator_m_s2;
  // Acceleration -> thrust vector, tilt-limited (vertical has priority).
  Vec3 f = m.mass_kg * (acc + m.gravity_m_s2 * Vec3::UnitZ());
  f.z() = std::max(f.z(), 0.1 * m.mass_kg * m.gravity_m_s2);
  const double fxy_max = f.z() * m.tan_max_tilt;
  const bool tilt_limited = NormXy(f) > fxy_max;
  f = LimitXy(f, fxy_max);
  if (!nav.on_ground) {
    if (!tilt_limited) {
      s.vel_integrator_m_s2.head<2>() += p.vel_xy_i_1_s2 * ev.head<2>() * dt;
      s.vel_integrator_m_s2 = LimitXy(s.vel_integrator_m_s2, p.vel_xy_i_max_m_s2);
    }
    s.vel_integrator_m_s2.z() = std::clamp(s.vel_integrator_m_s2.z() + p.vel_z_i_1_s2 * ev.z() * dt,
                                           -p.vel_z_i_max_m_s2, p.vel_z_i_max_m_s2);
  }
  s.thrust_vector_n = f;
  s.yaw_cos = std::cos(s.yaw_sp_rad);
  s.yaw_sin = std::sin(s.yaw_sp_rad);
  s.outer_valid = true;
}

ControlOutput UpdateAttitudeLoop(const AutopilotModel& m, const NavState& nav, AutopilotState& s) {
  const auto& p = m.p;
  const double dt = m.dt_s;
  if (nav.on_ground) s.rate_integrator_rad_s2.setZero();
  const Vec3& f = s.thrust_vector_n;
  const double fn = f.norm();
  // Desired thrust axis in the body frame.
  const Vec3 zd = nav.attitude.conjugate() * Vec3((1.0 / fn) * f);
  ControlOutput out;
  out.thrust_n = std::clamp(fn * zd.z(), 0.0, m.max_thrust_n);  // = f . current body z
  // Attitude error, tilt first (reduced attitude): rotation taking body z to zd.
  const double sin_tilt = zd.head<2>().norm();  // every tick: not the slower NormXy (hypot)
  const double tilt = std::atan2(sin_tilt, zd.z());
  const double k = sin_tilt > 1e-9 ? tilt / sin_tilt : 1.0;
  // Heading error: body x projected on the ground against the set-point.
  const Vec3 xw = nav.attitude * Vec3::UnitX();
  const double e_yaw =
      std::atan2(xw.x() * s.yaw_sin - xw.y() * s.yaw_cos, xw.x() * s.yaw_cos + xw.y() * s.yaw_sin);
  // Attitude -> body rates: e_tilt = (-zd.y, zd.x, 0) * k.
  const Vec3 wsp(
      std::clamp(p.angle_p_1_s * (-zd.y() * k), -p.max_rate_rad_s, p.max_rate_rad_s),
      std::clamp(p.angle_p_1_s * (zd.x() * k), -p.max_rate_rad_s, p.max_rate_rad_s),
      std::clamp(p.yaw_angle_p_1_s * e_yaw, -p.max_yaw_rate_rad_s, p.max_yaw_rate_rad_s));
  // Rates -> angular acceleration -> torque.
  const Vec3& w = nav.rate_body_rad_s;
  const Vec3 ew = wsp - w;
  if (!nav.on_ground) {
    constexpr double kRateIMax = 5.0;  // rad/s^2
    s.rate_integrator_rad_s2.head<2>() =
        (s.rate_integrator_rad_s2.head<2>() + p.rate_i_1_s2 * ew.head<2>() * dt)
            .cwiseMax(-kRateIMax)
            .cwiseMin(kRateIMax);
  }
  const Vec3 alpha(p.rate_p_1_s * ew.x() + s.rate_integrator_rad_s2.x(),
                   p.rate_p_1_s * ew.y() + s.rate_integrator_rad_s2.y(), p.yaw_rate_p_1_s * ew.z());
  const Vec3 iw = m.inertia_kg_m2.cwiseProduct(w);
  out.torque_body_nm = m.inertia_kg_m2.cwiseProduct(alpha) + w.cross(iw);
  return out;
}

}  // namespace swarmsim::engine
