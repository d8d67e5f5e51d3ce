#include "swarmsim/netsim/buildings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarmsim::netsim {

Buildings::Buildings(std::vector<Building> buildings, double cell_m)
    : buildings_(std::move(buildings)), cell_m_(cell_m) {
  if (!(cell_m > 0)) throw std::invalid_argument("buildings.grid_cell_m: must be > 0");
  if (buildings_.empty()) return;
  double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300;
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    const Building& b = buildings_[i];
    if (b.footprint.size() < 3) {
      throw std::invalid_argument("buildings[" + std::to_string(i) +
                                  "]: footprint has fewer than 3 vertices, needs >= 3");
    }
    if (!(b.height_m >= 0)) {
      throw std::invalid_argument("buildings[" + std::to_string(i) + "]: height_m must be >= 0");
    }
    Box box{1e300, 1e300, -1e300, -1e300};
    for (const Vec2& v : b.footprint) {
      box.min_x = std::min(box.min_x, v.x);
      box.min_y = std::min(box.min_y, v.y);
      box.max_x = std::max(box.max_x, v.x);
      box.max_y = std::max(box.max_y, v.y);
    }
    boxes_.push_back(box);
    min_x = std::min(min_x, box.min_x);
    min_y = std::min(min_y, box.min_y);
    max_x = std::max(max_x, box.max_x);
    max_y = std::max(max_y, box.max_y);
    max_height_m_ = std::max(max_height_m_, b.height_m);
  }
  origin_x_ = min_x;
  origin_y_ = min_y;
  cells_x_ = std::max(1, static_cast<int>(std::ceil((max_x - min_x) / cell_m_)) + 1);
  cells_y_ = std::max(1, static_cast<int>(std::ceil((max_y - min_y) / cell_m_)) + 1);
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(cells_x_) * cells_y_);
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const Box& box = boxes_[i];
    const int x0 = static_cast<int>((box.min_x - origin_x_) / cell_m_);
    const int x1 = static_cast<int>((box.max_x - origin_x_) / cell_m_);
    const int y0 = static_cast<int>((box.min_y - origin_y_) / cell_m_);
    const int y1 = static_cast<int>((box.max_y - origin_y_) / cell_m_);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        cells[static_cast<std::size_t>(y) * cells_x_ + x].push_back(static_cast<std::uint32_t>(i));
  }
  cell_start_.push_back(0);
  for (const auto& c : cells) {
    cell_items_.insert(cell_items_.end(), c.begin(), c.end());
    cell_start_.push_back(static_cast<std::uint32_t>(cell_items_.size()));
  }
  stamp_.assign(buildings_.size(), 0);
}

void Buildings::TraceOne(std::size_t i, const Vec3& a, const Vec3& b, double length_m,
                         Obstruction& out) const {
  const Building& bld = buildings_[i];
  const Box& box = boxes_[i];
  const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
  // Quick rejects: the segment's 2-D box misses the footprint's box, or the
  // ray is above the roof over the whole footprint box.
  if (std::max(a.x, b.x) < box.min_x || std::min(a.x, b.x) > box.max_x ||
      std::max(a.y, b.y) < box.min_y || std::min(a.y, b.y) > box.max_y)
    return;
  if (std::min(a.z, b.z) >= bld.height_m) return;
  // Parameters t in [0, 1] where the 2-D segment crosses footprint edges.
  double ts[64];
  std::vector<double> heap_ts;
  int n = 0;
  const std::size_t nv = bld.footprint.size();
  for (std::size_t k = 0; k < nv; ++k) {
    const Vec2 p = bld.footprint[k];
    const Vec2 q = bld.footprint[(k + 1) % nv];
    const double ex = q.x - p.x, ey = q.y - p.y;
    const double denom = dx * ey - dy * ex;
    if (denom == 0.0) continue;  // parallel: grazing contact is not a crossing
    const double wx = p.x - a.x, wy = p.y - a.y;
    const double t = (wx * ey - wy * ex) / denom;
    const double s = (wx * dy - wy * dx) / denom;
    if (t < 0.0 || t > 1.0 || s < 0.0 || s >= 1.0) continue;
    if (n < 64) ts[n++] = t; else heap_ts.push_back(t);
  }
  std::vector<double> all(ts, ts + n);
  all.insert(all.end(), heap_ts.begin(), heap_ts.end());
  std::sort(all.begin(), all.end());
  // Inside status at t = 0 by the even-odd rule on the start point.
  bool inside = false;
  for (std::size_t k = 0, j = nv - 1; k < nv; j = k++) {
    const Vec2 p = bld.footprint[k], q = bld.footprint[j];
    if ((p.y > a.y) != (q.y > a.y) && a.x < (q.x - p.x) * (a.y - p.y) / (q.y - p.y) + p.x)
      inside = !inside;
  }
  const double h = bld.height_m;
  const auto below = [&](double t) { return a.z + t * dz < h; };
  // Length of [t0, t1] where the ray is below the roof.
  const auto below_len = [&](double t0, double t1) {
    double lo = t0, hi = t1;
    if (dz == 0.0) {
      if (a.z >= h) return 0.0;
    } else {
      const double t_roof = (h - a.z) / dz;  // where z(t) = h
      if (dz > 0) hi = std::min(hi, t_roof); else lo = std::max(lo, t_roof);
    }
    return hi > lo ? (hi - lo) * length_m : 0.0;
  };
  double prev = 0.0;
  for (double t : all) {
    if (inside) out.inside_m += below_len(prev, t);
    if (below(t)) ++out.walls;
    inside = !inside;
    prev = t;
  }
  if (inside) out.inside_m += below_len(prev, 1.0);
}

Obstruction Buildings::Trace(const Vec3& a, const Vec3& b) const {
  Obstruction out;
  if (buildings_.empty() || std::min(a.z, b.z) >= max_height_m_) return out;
  const double length_m = Distance(a, b);
  ++query_;
  if (query_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    query_ = 1;
  }
  // Walk the grid cells the 2-D segment passes (Amanatides & Woo), clipped
  // to the grid.
  const double ax = (a.x - origin_x_) / cell_m_, ay = (a.y - origin_y_) / cell_m_;
  const double bx = (b.x - origin_x_) / cell_m_, by = (b.y - origin_y_) / cell_m_;
  const double len2d = std::hypot(bx - ax, by - ay);
  const int steps = static_cast<int>(std::ceil(len2d * 2.0)) + 1;
  // Sample the segment every half cell and visit the 3x3 neighbourhood of
  // each sample: conservative and simple.
  int last_cx = -1000000, last_cy = -1000000;
  for (int s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const int cx = static_cast<int>(std::floor(ax + t * (bx - ax)));
    const int cy = static_cast<int>(std::floor(ay + t * (by - ay)));
    if (cx == last_cx && cy == last_cy) continue;
    last_cx = cx;
    last_cy = cy;
    for (int y = cy - 1; y <= cy + 1; ++y) {
      if (y < 0 || y >= cells_y_) continue;
      for (int x = cx - 1; x <= cx + 1; ++x) {
        if (x < 0 || x >= cells_x_) continue;
        const std::size_t c = static_cast<std::size_t>(y) * cells_x_ + x;
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const std::uint32_t i = cell_items_[k];
          if (stamp_[i] == query_) continue;
          stamp_[i] = query_;
          TraceOne(i, a, b, length_m, out);
        }
      }
    }
  }
  return out;
}

double Buildings::LossDb(const Vec3& a, const Vec3& b, const BuildingParams& params) const {
  const Obstruction o = Trace(a, b);
  return params.wall_loss_db * o.walls + params.inside_loss_db_per_m * o.inside_m;
}

}  // namespace swarmsim::netsim
