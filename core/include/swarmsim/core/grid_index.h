// A uniform 2-D grid over axis-aligned boxes in the x-y plane: which items may
// touch a region, without testing them all. Points are boxes of zero size. The
// grid is dense (a CSR table cell -> items) over the items' bounding box, with
// its cell count capped, so very spread-out inputs only get coarser cells; a
// query's candidate set depends on the cells, so callers test candidates
// exactly and results never depend on the cell size.
//
// Used for the radio's receiver culling, the building index of ray tracing,
// the engine's near-miss pairs and the take-off planner's close flight paths.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim {

/// An axis-aligned box in the x-y plane [m]; min <= max.
struct Box2 {
  Vec2 min = Vec2::Zero();  ///< south-west corner
  Vec2 max = Vec2::Zero();  ///< north-east corner

  /// The box of one point.
  static Box2 Point(const Vec2& p) { return {p, p}; }
  /// The box of `p` grown by `r` on every side.
  static Box2 Around(const Vec2& p, double r) { return {p.array() - r, p.array() + r}; }
  /// This box grown by `r` on every side.
  Box2 Grown(double r) const { return {min.array() - r, max.array() + r}; }
  /// True if the two boxes share a point (edges included).
  bool Overlaps(const Box2& o) const {
    return min.x() <= o.max.x() && o.min.x() <= max.x() && min.y() <= o.max.y() &&
           o.min.y() <= max.y();
  }
};

/// The grid. Build() replaces its content; queries are const and thread-safe.
class GridIndex {
 public:
  /// A range of cell coordinates, inclusive.
  struct CellRange {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  ///< first and last cell column and row
  };

  /// An empty grid.
  GridIndex() = default;

  /// Indexes `boxes` (item i is boxes[i]) with square cells of at least `cell_m`
  /// (> 0, finite), grown so that there are at most `max_cells` cells (>= 1).
  /// Every box must be finite (aborts otherwise).
  void Build(std::span<const Box2> boxes, double cell_m, std::size_t max_cells = 1u << 20);

  /// The cells `region` overlaps, clamped to the grid (empty if it misses the grid).
  CellRange CellsOf(const Box2& region) const;
  /// Items registered in cell (cx, cy), ascending; the cell must be on the grid.
  std::span<const std::uint32_t> Items(int cx, int cy) const;
  /// Calls f(item) for every item of every cell `region` overlaps, cell by cell
  /// (row-major) and ascending within a cell. An item spanning several cells is
  /// visited once per cell; a point item once.
  template <class F>
  void ForEachInCells(const Box2& region, F&& f) const {
    const CellRange r = CellsOf(region);
    for (int cy = r.y0; cy <= r.y1; ++cy) {
      for (int cx = r.x0; cx <= r.x1; ++cx) {
        for (std::uint32_t item : Items(cx, cy)) f(item);
      }
    }
  }
  /// Appends every item in the cells `region` overlaps to `out`, each once, ascending.
  void Candidates(const Box2& region, std::vector<std::uint32_t>& out) const;

  /// Number of items indexed.
  std::size_t size() const { return item_count_; }
  /// Cell edge [m] (>= the requested one).
  double cell_m() const { return cell_m_; }
  /// Cells along x and along y (0 for an empty grid).
  int cells_x() const { return cells_x_; }
  int cells_y() const { return cells_y_; }
  /// South-west corner of cell (0, 0) [m].
  const Vec2& origin() const { return origin_; }
  /// Column of x [m] (may be off the grid).
  int CellX(double x) const;
  /// Row of y [m] (may be off the grid).
  int CellY(double y) const;

 private:
  Vec2 origin_ = Vec2::Zero();
  double cell_m_ = 1.0;
  int cells_x_ = 0, cells_y_ = 0;
  std::size_t item_count_ = 0;
  std::vector<std::uint32_t> start_;  // CSR: cell c holds items_[start_[c] .. start_[c + 1])
  std::vector<std::uint32_t> items_;
};

}  // namespace swarmsim
