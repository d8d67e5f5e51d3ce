// Buildings as 3-D obstacles: a footprint polygon extruded from the ground
// (z = 0) to a flat roof. A link is attenuated by
//   wall_loss_db * walls + inside_loss_db_per_m * metres_inside
// counted only for the part of the straight 3-D ray below the roof: a wall
// counts when the ray crosses the footprint's boundary at a height below
// the roof; leaving through the roof is not a wall. So two UAVs above a
// roof lose nothing to it. The footprints' bounding boxes are indexed in a
// GridIndex; a ray walks exactly the cells its 2-D segment passes (Amanatides &
// Woo) and skips a cell whose tallest roof is below the ray over it.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "swarmsim/core/grid_index.h"
#include "swarmsim/core/vec.h"
#include "swarmsim/netsim/config.h"
#include "swarmsim/world/building.h"

namespace swarmsim::netsim {

// The world's building type (swarmsim/world/building.h).
using world::Building;

// What a ray crosses below the roofs.
struct Obstruction {
  int walls = 0;        // walls crossed below the roof
  double inside_m = 0;  // metres of the 3-D ray inside buildings below the roof
};

// The building data set with its spatial index. Immutable after construction.
class Buildings {
 public:
  // An empty set.
  Buildings() = default;
  // Indexes `buildings` with cells of `cell_m` metres; throws
  // std::invalid_argument for a footprint with fewer than 3 vertices or a
  // negative height.
  explicit Buildings(std::vector<Building> buildings, double cell_m = 50.0);

  // Working storage of a search (the buildings it has visited). Searches that
  // run at the same time on several threads need one each.
  struct Visits {
    std::vector<std::uint32_t> stamp;  // per building: the last search that visited it
    std::uint32_t search = 0;          // the current search
  };

  // What the ray from a to b crosses.
  Obstruction Trace(const Vec3& a, const Vec3& b) const;
  // Attenuation of the ray from a to b in dB with `params`. With a finite
  // `stop_db` the search may stop as soon as the loss exceeds it and return
  // that partial loss (> stop_db); below stop_db the result is exact. `visits`:
  // the caller's working storage, or null for the set's own (one thread at a time).
  double LossDb(const Vec3& a, const Vec3& b, const BuildingParams& params,
                double stop_db = INFINITY, Visits* visits = nullptr) const;

  // The buildings, in input order.
  const std::vector<Building>& All() const { return buildings_; }
  // True when there are none.
  bool Empty() const { return buildings_.empty(); }

 private:
  Obstruction TraceUntil(const Vec3& a, const Vec3& b, const BuildingParams* params, double stop_db,
                         Visits& visits) const;
  void TraceOne(std::size_t i, const Vec3& a, const Vec3& b, double length_m,
                Obstruction& out) const;

  std::vector<Building> buildings_;
  std::vector<Box2> boxes_;              // footprint bounding boxes, by building
  double max_height_m_ = 0;              // tallest roof
  GridIndex grid_;                       // buildings by the cells their boxes overlap
  std::vector<double> cell_max_height_;  // tallest roof overlapping each cell (row-major)
  mutable Visits visits_;                // of the searches without their own
};

}  // namespace swarmsim::netsim
