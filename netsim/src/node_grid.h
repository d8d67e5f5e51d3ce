// A uniform 2-D grid of node positions for culling receivers by distance.
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::netsim {

// Buckets nodes by (x, y) cell; Query returns candidates within a 3-D radius.
class NodeGrid {
 public:
  // Rebuilds the grid over `positions` with square cells of `cell_m`.
  void Build(const std::vector<Vec3>& positions, double cell_m);
  // Appends to `out` every node whose 3-D distance to `p` is <= radius_m,
  // in increasing node index.
  void Query(const Vec3& p, double radius_m, std::vector<int>& out) const;

 private:
  double cell_m_ = 100.0;
  double origin_x_ = 0, origin_y_ = 0;
  int cells_x_ = 0, cells_y_ = 0;
  std::vector<std::uint32_t> start_;  // CSR: cell -> nodes
  std::vector<int> items_;
  const std::vector<Vec3>* positions_ = nullptr;
};

}  // namespace swarmsim::netsim
