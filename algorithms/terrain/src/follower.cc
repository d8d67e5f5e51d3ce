// The terrain follower's update (thesis Fig. 7.9).
#include "swarmsim/terrain/follower.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::terrain {

double VerticalSpeed(const FollowParams& p, double error_m, FollowState& state) {
  // No derivative kick on the first update: e[t-1] = e[t].
  const double previous = state.has_previous ? state.previous_error_m : error_m;
  const double v = p.kp * error_m + p.kd * (error_m - previous) / p.period_s;
  state.has_previous = true;
  state.previous_error_m = error_m;
  return std::clamp(v, -p.max_vertical_mps, p.max_vertical_mps);
}

FollowStep FollowUpdate(const FollowParams& p, const world::DemGrid& dem,
                        const Vec3& position, const Vec2& target, double height_agl_m,
                        FollowState& state) {
  FollowStep out;
  const double ux = target.x() - position.x(), uy = target.y() - position.y();
  const double distance = std::hypot(ux, uy);
  // û (eq. 7.7); at the waypoint there is no direction and no look-ahead.
  const double dx = distance > 1e-6 ? ux / distance : 0.0,
               dy = distance > 1e-6 ? uy / distance : 0.0;
  const double ahead = std::min(p.look_ahead_m, distance);
  out.reference_m =
      world::HeightAt(dem, position.x() + ahead * dx, position.y() + ahead * dy) + height_agl_m;
  out.error_m = out.reference_m - position.z();
  const double vz = VerticalSpeed(p, out.error_m, state);
  out.horizontal_stopped = std::fabs(vz) > p.stop_fraction * p.max_vertical_mps;
  const double speed =
      out.horizontal_stopped
          ? 0.0
          : std::min(p.max_horizontal_mps, std::sqrt(2.0 * p.brake_decel_mps2 * distance));
  out.velocity_mps = Vec3(speed * dx, speed * dy, vz);
  return out;
}

}  // namespace swarmsim::terrain
