#include "swarmsim/reconfig/encounters.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmsim::reconfig {
namespace {

// Minimum over t in [0, duration] of |r0 + w·t|.
double MinOverPiece(const Vec3& r0, const Vec3& w, double duration) {
  const double ww = w.squaredNorm();
  double t = ww > 0 ? -r0.dot(w) / ww : 0.0;
  t = std::clamp(t, 0.0, duration);
  return (r0 + t * w).norm();
}

}  // namespace

double SimultaneousMinDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1,
                               double speed_mps) {
  const double la = (a0 - a1).norm(), lb = (b0 - b1).norm();
  const double ta = la / speed_mps, tb = lb / speed_mps;
  const Vec3 va = la > 0 ? Vec3((speed_mps / la) * (a1 - a0)) : Vec3::Zero();
  const Vec3 vb = lb > 0 ? Vec3((speed_mps / lb) * (b1 - b0)) : Vec3::Zero();
  // Piece 1: both moving until the first stops; piece 2: one moving, the other held.
  const double t1 = std::min(ta, tb);
  double best = MinOverPiece(a0 - b0, va - vb, t1);
  const Vec3 a_t1 = a0 + t1 * va, b_t1 = b0 + t1 * vb;
  const Vec3 w2 = ta > tb ? va : Vec3(-vb);
  best = std::min(best, MinOverPiece(a_t1 - b_t1, w2, std::max(ta, tb) - t1));
  return best;
}

Encounters StageEncounters(std::span<const std::array<Vec3, kStages + 1>> way,
                           const MotionParams& motion, double threshold_m) {
  Encounters out;
  out.min_distance_m.fill(std::numeric_limits<double>::infinity());
  const std::array<double, kStages> speed{motion.vertical_mps, motion.horizontal_mps,
                                          motion.vertical_mps};
  for (std::size_t a = 0; a < way.size(); ++a) {
    for (std::size_t b = a + 1; b < way.size(); ++b) {
      bool close = false;
      for (int s = 0; s < kStages; ++s) {
        const auto k = static_cast<std::size_t>(s);
        const double d =
            SimultaneousMinDistance(way[a][k], way[a][k + 1], way[b][k], way[b][k + 1], speed[k]);
        out.min_distance_m[k] = std::min(out.min_distance_m[k], d);
        close = close || d < threshold_m;
      }
      if (close) out.colliding.push_back({static_cast<int>(a), static_cast<int>(b)});
    }
  }
  out.potential_collisions = static_cast<int>(out.colliding.size());
  return out;
}

}  // namespace swarmsim::reconfig
