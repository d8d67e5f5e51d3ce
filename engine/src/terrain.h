// Terrain height queries (flat ground or bilinear DEM), matching the ODE
// geometry up to the heightfield's per-cell triangulation.
#pragma once

#include "swarmsim/engine/world_params.h"

namespace swarmsim::engine {

class Terrain {
 public:
  explicit Terrain(const WorldParams& world);
  // Height of the ground at (x, y), m. Outside the DEM: its minimum (as the physics).
  double HeightM(double x_m, double y_m) const;

 private:
  double flat_m_ = 0.0;
  DemGrid dem_;
  double min_m_ = 0.0;
};

}  // namespace swarmsim::engine
