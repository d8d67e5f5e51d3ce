// Bilinear height sampling of a DEM grid.
#include <algorithm>

#include "swarmsim/world/dem.h"

namespace swarmsim::world {

bool Contains(const DemGrid& g, double x, double y) {
  const double fx = (x - g.xll_m) / g.cell_size_m;
  const double fy = (y - g.yll_m) / g.cell_size_m;
  return fx >= 0.0 && fy >= 0.0 && fx <= g.ncols - 1 && fy <= g.nrows - 1;
}

double MinHeightM(const DemGrid& g) {
  return *std::min_element(g.heights_m.begin(), g.heights_m.end());
}

double HeightAt(const DemGrid& g, double x, double y) {
  if (!Contains(g, x, y)) return MinHeightM(g);
  const double fx = (x - g.xll_m) / g.cell_size_m;
  const double fy = (y - g.yll_m) / g.cell_size_m;  // from the south row
  const int i = std::min(static_cast<int>(fx), g.ncols - 2);
  const int js = std::min(static_cast<int>(fy), g.nrows - 2);
  const double tx = fx - i, ty = fy - js;
  auto at = [&](int col, int row_from_south) {
    return g.heights_m[static_cast<std::size_t>(g.nrows - 1 - row_from_south) * g.ncols + col];
  };
  const double h00 = at(i, js), h10 = at(i + 1, js), h01 = at(i, js + 1), h11 = at(i + 1, js + 1);
  return (1 - ty) * ((1 - tx) * h00 + tx * h10) + ty * ((1 - tx) * h01 + tx * h11);
}

}  // namespace swarmsim::world
