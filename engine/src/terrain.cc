// Terrain height queries: flat ground, the DEM (shared sampler) and roofs.
#include "terrain.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::engine {

Terrain::Terrain(const WorldParams& world) : flat_m_(world.ground_height_m), dem_(world.dem) {
  if (dem_.ncols > 0) min_m_ = world::MinHeightM(dem_);
  for (const Building& b : world.buildings) {
    Roof r{b.footprint_m, 1e300, 1e300, -1e300, -1e300, b.base_m + b.height_m};
    for (const auto& v : b.footprint_m) {
      r.min_x = std::min(r.min_x, v[0]);
      r.min_y = std::min(r.min_y, v[1]);
      r.max_x = std::max(r.max_x, v[0]);
      r.max_y = std::max(r.max_y, v[1]);
    }
    roofs_.push_back(std::move(r));
  }
}

double Terrain::SurfaceBelowM(double x, double y, double z_max) const {
  double h = HeightM(x, y);
  for (const Roof& r : roofs_) {
    if (r.top_m <= h || r.top_m > z_max || x < r.min_x || x > r.max_x || y < r.min_y || y > r.max_y)
      continue;
    bool inside = false;  // even-odd ray casting
    const auto& p = r.polygon;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      if ((p[i][1] > y) != (p[j][1] > y) &&
          x < (p[j][0] - p[i][0]) * (y - p[i][1]) / (p[j][1] - p[i][1]) + p[i][0])
        inside = !inside;
    }
    if (inside) h = r.top_m;
  }
  return h;
}

double Terrain::HeightM(double x, double y) const {
  if (dem_.ncols == 0) return flat_m_;
  return world::Contains(dem_, x, y) ? world::HeightAt(dem_, x, y) : min_m_;
}

}  // namespace swarmsim::engine
