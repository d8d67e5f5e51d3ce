// Terrain height queries (flat ground or bilinear DEM), matching the ODE
// geometry up to the heightfield's per-cell triangulation, and the surface a
// downward rangefinder would see (terrain or a roof).
#pragma once

#include <vector>

#include "swarmsim/engine/world_params.h"

namespace swarmsim::engine {

class Terrain {
 public:
  explicit Terrain(const WorldParams& world);
  // Height of the ground at (x, y), m. Outside the DEM: its minimum (as the physics).
  double HeightM(double x_m, double y_m) const;
  // Highest surface under (x, y) not above z_max_m: terrain or a building roof, m.
  double SurfaceBelowM(double x_m, double y_m, double z_max_m) const;

 private:
  struct Roof {
    std::vector<Vec2> polygon;
    double min_x, min_y, max_x, max_y, top_m;
  };
  std::vector<Roof> roofs_;
  double flat_m_ = 0.0;
  DemGrid dem_;
  double min_m_ = 0.0;
};

}  // namespace swarmsim::engine
