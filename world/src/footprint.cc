#include "swarmsim/world/footprint.h"

namespace swarmsim::world {

bool InFootprint(const Building& building, const Vec2& point_m) {
  const std::vector<Vec2>& f = building.footprint_m;
  const double x = point_m.x(), y = point_m.y();
  bool in = false;
  for (std::size_t k = 0, j = f.size() - 1; k < f.size(); j = k++) {
    const Vec2& p = f[k];
    const Vec2& q = f[j];
    if ((p.y() > y) != (q.y() > y) && x < (q.x() - p.x()) * (y - p.y()) / (q.y() - p.y()) + p.x())
      in = !in;
  }
  return in;
}

}  // namespace swarmsim::world
