#include "node_grid.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::netsim {

void NodeGrid::Build(const std::vector<Vec3>& positions, double cell_m) {
  positions_ = &positions;
  cell_m_ = cell_m;
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  if (!positions.empty()) {
    min_x = max_x = positions[0].x();
    min_y = max_y = positions[0].y();
  }
  for (const Vec3& p : positions) {
    min_x = std::min(min_x, p.x());
    min_y = std::min(min_y, p.y());
    max_x = std::max(max_x, p.x());
    max_y = std::max(max_y, p.y());
  }
  origin_x_ = min_x;
  origin_y_ = min_y;
  // Bound the grid to about 1M cells for very spread-out swarms (the grid
  // only accelerates Query; its result does not depend on the cell size).
  cell_m_ = std::max(cell_m_, std::max(max_x - min_x, max_y - min_y) / 1024.0);
  cells_x_ = static_cast<int>((max_x - min_x) / cell_m_) + 1;
  cells_y_ = static_cast<int>((max_y - min_y) / cell_m_) + 1;
  const std::size_t cells = static_cast<std::size_t>(cells_x_) * cells_y_;
  std::vector<std::uint32_t> count(cells + 1, 0);
  std::vector<std::uint32_t> cell_of(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const int cx = static_cast<int>((positions[i].x() - origin_x_) / cell_m_);
    const int cy = static_cast<int>((positions[i].y() - origin_y_) / cell_m_);
    cell_of[i] = static_cast<std::uint32_t>(cy) * cells_x_ + cx;
    ++count[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  start_ = count;
  items_.assign(positions.size(), 0);
  for (std::size_t i = 0; i < positions.size(); ++i)
    items_[count[cell_of[i]]++] = static_cast<int>(i);
}

void NodeGrid::Query(const Vec3& p, double radius_m, std::vector<int>& out) const {
  const std::size_t first = out.size();
  const int x0 =
      std::max(0, static_cast<int>(std::floor((p.x() - radius_m - origin_x_) / cell_m_)));
  const int y0 =
      std::max(0, static_cast<int>(std::floor((p.y() - radius_m - origin_y_) / cell_m_)));
  const int x1 = std::min(cells_x_ - 1,
                          static_cast<int>(std::floor((p.x() + radius_m - origin_x_) / cell_m_)));
  const int y1 = std::min(cells_y_ - 1,
                          static_cast<int>(std::floor((p.y() + radius_m - origin_y_) / cell_m_)));
  const double r2 = radius_m * radius_m;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * cells_x_ + x;
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const Vec3& q = (*positions_)[items_[k]];
        const double dx = q.x() - p.x(), dy = q.y() - p.y(), dz = q.z() - p.z();
        if (dx * dx + dy * dy + dz * dz <= r2) out.push_back(items_[k]);
      }
    }
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

}  // namespace swarmsim::netsim
