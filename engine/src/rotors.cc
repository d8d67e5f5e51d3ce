// Rotor forces, motor lag and the saturating mixer.
#include "rotors.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarmsim::engine {

RotorModel MakeRotorModel(const VehicleParams& p, double dt_s) {
  RotorModel m;
  m.count = static_cast<int>(p.rotors.size());
  if (m.count < 4 || m.count > kMaxRotors)
    throw std::invalid_argument("vehicle.rotors: " + std::to_string(m.count) +
                                " rotors, allowed 4.." + std::to_string(kMaxRotors));
  m.kf = p.thrust_coefficient_n_s2;
  m.km = p.moment_constant_m;
  m.w_max = p.max_rotor_speed_rad_s;
  m.w_idle = p.idle_rotor_speed_rad_s;
  m.alpha_up = 1.0 - std::exp(-dt_s / p.motor_time_constant_up_s);
  m.alpha_down = 1.0 - std::exp(-dt_s / p.motor_time_constant_down_s);
  m.rotor_drag = p.rotor_drag_coefficient_n_s_m;
  m.thrust_min_n = m.kf * m.w_idle * m.w_idle;
  m.thrust_max_n = m.kf * m.w_max * m.w_max;
  // Allocation A (4 x n): [thrust; roll; pitch; yaw] = A * rotor thrusts.
  Eigen::Matrix<double, 4, Eigen::Dynamic, Eigen::ColMajor, 4, kMaxRotors> a(4, m.count);
  for (int i = 0; i < m.count; ++i) {
    m.x_m[i] = p.rotors[i].position_m.x();
    m.y_m[i] = p.rotors[i].position_m.y();
    m.spin[i] = p.rotors[i].spin >= 0 ? 1.0 : -1.0;
    a.col(i) << 1.0, m.y_m[i], -m.x_m[i], -m.spin[i] * m.km;
  }
  // The mixer is the pseudo-inverse A^T (A A^T)^-1.
  const Eigen::FullPivLU<Eigen::Matrix4d> aat(a * a.transpose());
  if (aat.rank() < 4)
    throw std::invalid_argument(
        "vehicle.rotors: layout cannot produce independent roll, pitch, yaw");
  m.mix.topRows(m.count) = a.transpose() * aat.inverse();
  return m;
}

void StepMotors(const RotorModel& m, const double* w_cmd, RotorState& s) {
  for (int i = 0; i < m.count; ++i) {
    if (s.failed_mask & (1u << i)) {
      s.w_rad_s[i] = 0.0;
      continue;
    }
    const double e = w_cmd[i] - s.w_rad_s[i];
    s.w_rad_s[i] += e * (e > 0.0 ? m.alpha_up : m.alpha_down);
  }
}

RotorWrench ComputeRotorWrench(const RotorModel& m, const RotorState& s, const Vec3& v_air) {
  RotorWrench out;
  double thrust = 0.0, tx = 0.0, ty = 0.0, tz = 0.0, wsum = 0.0, power = 0.0;
  for (int i = 0; i < m.count; ++i) {
    const double w = s.w_rad_s[i];
    const double f = m.kf * w * w;
    thrust += f;
    tx += m.y_m[i] * f;
    ty -= m.x_m[i] * f;
    tz -= m.spin[i] * m.km * f;
    wsum += w;
    power += m.km * f * w;
  }
  out.force_body_n =
      Vec3(-m.rotor_drag * wsum * v_air.x(), -m.rotor_drag * wsum * v_air.y(), thrust);
  out.torque_body_nm = Vec3(tx, ty, tz);
  out.shaft_power_w = power;
  return out;
}

void Mix(const RotorModel& m, double thrust_n, const Vec3& torque, double* w_cmd) {
  const int n = m.count;
  std::array<double, kMaxRotors> rp{}, yaw{}, att{};
  double rp_lo = 1e300, rp_hi = -1e300;
  for (int i = 0; i < n; ++i) {
    rp[i] = m.mix(i, 1) * torque.x() + m.mix(i, 2) * torque.y();
    yaw[i] = m.mix(i, 3) * torque.z();
    rp_lo = std::min(rp_lo, rp[i]);
    rp_hi = std::max(rp_hi, rp[i]);
  }
  const double range = m.thrust_max_n - m.thrust_min_n;
  double rp_scale = 1.0;
  if (rp_hi - rp_lo > range) rp_scale = range / (rp_hi - rp_lo);  // roll/pitch first
  // Largest yaw fraction k in [0, 1] that still fits the range (bisection).
  auto span = [&](double k) {
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < n; ++i) {
      const double v = rp_scale * rp[i] + k * yaw[i];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    return hi - lo;
  };
  double k = 1.0;
  if (span(1.0) > range) {
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 12; ++it) {
      const double mid = 0.5 * (lo + hi);
      (span(mid) > range ? hi : lo) = mid;
    }
    k = lo;
  }
  double att_lo = 1e300, att_hi = -1e300;
  for (int i = 0; i < n; ++i) {
    att[i] = rp_scale * rp[i] + k * yaw[i];
    att_lo = std::min(att_lo, att[i]);
    att_hi = std::max(att_hi, att[i]);
  }
  // Collective per rotor: as asked, but shifted so the attitude part fits (attitude before thrust).
  const double c_lo = m.thrust_min_n - att_lo, c_hi = m.thrust_max_n - att_hi;
  const double c = std::clamp(thrust_n / n, c_lo, std::max(c_lo, c_hi));
  for (int i = 0; i < n; ++i) {
    const double f = std::clamp(c + att[i], m.thrust_min_n, m.thrust_max_n);
    w_cmd[i] = std::sqrt(f / m.kf);
  }
}

}  // namespace swarmsim::engine
