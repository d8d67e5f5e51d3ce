#include "swarmsim/core/grid_index.h"

#include <algorithm>
#include <cmath>

#include "swarmsim/core/check.h"

namespace swarmsim {

void GridIndex::Build(std::span<const Box2> boxes, double cell_m, std::size_t max_cells) {
  SWARMSIM_DEMAND(cell_m > 0 && std::isfinite(cell_m) && max_cells >= 1);
  item_count_ = boxes.size();
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
  if (!boxes.empty()) {
    lo = boxes[0].min;
    hi = boxes[0].max;
  }
  for (const Box2& b : boxes) {
    SWARMSIM_DEMAND(b.min.allFinite() && b.max.allFinite());
    lo = lo.cwiseMin(b.min);
    hi = hi.cwiseMax(b.max);
  }
  origin_ = lo;
  const Vec2 extent = hi - lo;
  // The smallest cell >= cell_m whose grid has at most max_cells cells.
  cell_m_ = cell_m;
  const double needed = (extent.x() / cell_m_ + 1.0) * (extent.y() / cell_m_ + 1.0);
  if (needed > static_cast<double>(max_cells)) {
    cell_m_ =
        std::max(cell_m_, std::sqrt(extent.x() * extent.y() / static_cast<double>(max_cells)));
    cell_m_ = std::max({cell_m_, extent.x() / static_cast<double>(max_cells),
                        extent.y() / static_cast<double>(max_cells)});
    while ((std::floor(extent.x() / cell_m_) + 1.0) * (std::floor(extent.y() / cell_m_) + 1.0) >
           static_cast<double>(max_cells)) {
      cell_m_ *= 1.0625;
    }
  }
  cells_x_ = boxes.empty() ? 0 : static_cast<int>(extent.x() / cell_m_) + 1;
  cells_y_ = boxes.empty() ? 0 : static_cast<int>(extent.y() / cell_m_) + 1;
  const std::size_t cells = static_cast<std::size_t>(cells_x_) * static_cast<std::size_t>(cells_y_);
  start_.assign(cells + 1, 0);
  // Count, prefix-sum, fill: items land in each cell in ascending order.
  for (const Box2& b : boxes) {
    const CellRange r = CellsOf(b);
    for (int cy = r.y0; cy <= r.y1; ++cy)
      for (int cx = r.x0; cx <= r.x1; ++cx)
        ++start_[static_cast<std::size_t>(cy) * cells_x_ + cx + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  items_.assign(cells == 0 ? 0 : start_[cells], 0);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - (cells == 0 ? 0 : 1));
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const CellRange r = CellsOf(boxes[i]);
    for (int cy = r.y0; cy <= r.y1; ++cy)
      for (int cx = r.x0; cx <= r.x1; ++cx)
        items_[fill[static_cast<std::size_t>(cy) * cells_x_ + cx]++] =
            static_cast<std::uint32_t>(i);
  }
}

int GridIndex::CellX(double x) const {
  return static_cast<int>(std::floor((x - origin_.x()) / cell_m_));
}

int GridIndex::CellY(double y) const {
  return static_cast<int>(std::floor((y - origin_.y()) / cell_m_));
}

GridIndex::CellRange GridIndex::CellsOf(const Box2& region) const {
  if (cells_x_ == 0 || !(region.min.x() <= region.max.x()) || !(region.min.y() <= region.max.y()))
    return {};
  // Clamp in floating point first, so that far-off regions cannot overflow an int.
  const auto clamp_cell = [](double v, int n) {
    return static_cast<int>(std::clamp(std::floor(v), -1.0, static_cast<double>(n)));
  };
  CellRange r;
  r.x0 = std::max(0, clamp_cell((region.min.x() - origin_.x()) / cell_m_, cells_x_));
  r.y0 = std::max(0, clamp_cell((region.min.y() - origin_.y()) / cell_m_, cells_y_));
  r.x1 = std::min(cells_x_ - 1, clamp_cell((region.max.x() - origin_.x()) / cell_m_, cells_x_));
  r.y1 = std::min(cells_y_ - 1, clamp_cell((region.max.y() - origin_.y()) / cell_m_, cells_y_));
  if (r.x0 > r.x1 || r.y0 > r.y1) return {};
  return r;
}

std::span<const std::uint32_t> GridIndex::Items(int cx, int cy) const {
  SWARMSIM_ASSERT(cx >= 0 && cx < cells_x_ && cy >= 0 && cy < cells_y_);
  const std::size_t c = static_cast<std::size_t>(cy) * cells_x_ + cx;
  return {items_.data() + start_[c], items_.data() + start_[c + 1]};
}

void GridIndex::Candidates(const Box2& region, std::vector<std::uint32_t>& out) const {
  const std::size_t first = out.size();
  ForEachInCells(region, [&](std::uint32_t item) { out.push_back(item); });
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(first), out.end()), out.end());
}

}  // namespace swarmsim
