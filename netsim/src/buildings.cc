#include "swarmsim/netsim/buildings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "swarmsim/world/footprint.h"

namespace swarmsim::netsim {

Buildings::Buildings(std::vector<Building> buildings, double cell_m)
    : buildings_(std::move(buildings)) {
  if (!(cell_m > 0 && std::isfinite(cell_m)))
    throw std::invalid_argument("buildings.grid_cell_m: must be > 0");
  if (buildings_.empty()) return;
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    const Building& b = buildings_[i];
    if (b.footprint_m.size() < 3) {
      throw std::invalid_argument("buildings[" + std::to_string(i) +
                                  "]: footprint has fewer than 3 vertices, needs >= 3");
    }
    if (!(b.height_m >= 0)) {
      throw std::invalid_argument("buildings[" + std::to_string(i) + "]: height_m must be >= 0");
    }
    Box2 box = Box2::Point(b.footprint_m.front());
    for (const Vec2& v : b.footprint_m) {
      box.min = box.min.cwiseMin(v);
      box.max = box.max.cwiseMax(v);
    }
    boxes_.push_back(box);
    max_height_m_ = std::max(max_height_m_, b.roof_m());
  }
  // At most about 4M cells, whatever the extent (results do not depend on it).
  grid_.Build(boxes_, cell_m, std::size_t{1} << 22);
  cell_max_height_.assign(static_cast<std::size_t>(grid_.cells_x()) * grid_.cells_y(), 0.0);
  for (int cy = 0; cy < grid_.cells_y(); ++cy) {
    for (int cx = 0; cx < grid_.cells_x(); ++cx) {
      double& h = cell_max_height_[static_cast<std::size_t>(cy) * grid_.cells_x() + cx];
      for (std::uint32_t i : grid_.Items(cx, cy)) h = std::max(h, buildings_[i].roof_m());
    }
  }
}

void Buildings::TraceOne(std::size_t i, const Vec3& a, const Vec3& b, double length_m,
                         Obstruction& out) const {
  const Building& bld = buildings_[i];
  const Box2& box = boxes_[i];
  const double dx = b.x() - a.x(), dy = b.y() - a.y(), dz = b.z() - a.z();
  // Clip the 2-D segment to the footprint's box (slab method): [t_lo, t_hi].
  double t_lo = 0.0, t_hi = 1.0;
  const auto clip = [&](double p0, double d, double lo, double hi) {
    if (d == 0.0) return p0 >= lo && p0 <= hi;
    double t0 = (lo - p0) / d, t1 = (hi - p0) / d;
    if (t0 > t1) std::swap(t0, t1);
    t_lo = std::max(t_lo, t0);
    t_hi = std::min(t_hi, t1);
    return t_lo <= t_hi;
  };
  if (!clip(a.x(), dx, box.min.x(), box.max.x()) || !clip(a.y(), dy, box.min.y(), box.max.y()))
    return;
  // The ray is above the roof wherever it is over the box.
  if (std::min(a.z() + t_lo * dz, a.z() + t_hi * dz) >= bld.roof_m()) return;
  // Parameters t in [0, 1] where the 2-D segment crosses footprint edges.
  constexpr int kMaxInline = 64;
  double inline_ts[kMaxInline];
  std::vector<double> many;
  int n = 0;
  const std::size_t nv = bld.footprint_m.size();
  for (std::size_t k = 0; k < nv; ++k) {
    const Vec2 p = bld.footprint_m[k];
    const Vec2 q = bld.footprint_m[(k + 1) % nv];
    const double ex = q.x() - p.x(), ey = q.y() - p.y();
    const double denom = dx * ey - dy * ex;
    if (denom == 0.0) continue;  // parallel: grazing contact is not a crossing
    const double wx = p.x() - a.x(), wy = p.y() - a.y();
    const double num_t = wx * ey - wy * ex, num_s = wx * dy - wy * dx;
    // t = num_t / denom in [0, 1] and s = num_s / denom in [0, 1], without dividing.
    if (denom > 0 ? (num_t < 0 || num_t > denom || num_s < 0 || num_s > denom)
                  : (num_t > 0 || num_t < denom || num_s > 0 || num_s < denom))
      continue;
    const double t = num_t / denom;
    if (n < kMaxInline) {
      inline_ts[n++] = t;
    } else {
      if (many.empty()) many.assign(inline_ts, inline_ts + kMaxInline);
      many.push_back(t);
    }
  }
  const bool start_in_box =
      a.x() >= box.min.x() && a.x() <= box.max.x() && a.y() >= box.min.y() && a.y() <= box.max.y();
  if (n == 0 && !start_in_box) return;  // no crossing, start outside: a miss
  // Boundary points 0 = u_0 < u_1 < ... < u_m = 1 along the segment, merging
  // crossings closer than kMergeT (a vertex hit yields two equal crossings).
  // Each interval is classified by whether its midpoint is strictly inside
  // the footprint (farther than kEdgeM from every edge), so touching a corner
  // or running along a wall counts as outside: nothing is attenuated by a
  // contact of zero length, whichever grid cells were visited.
  // u: the sorted boundary parameters, in a stack buffer unless there are
  // very many crossings.
  double stack_u[kMaxInline + 2];
  double* u = stack_u;
  std::size_t m = 0;
  if (!many.empty()) {
    many.push_back(0.0);
    many.push_back(1.0);
    u = many.data();
    m = many.size();
  } else {
    stack_u[0] = 0.0;
    stack_u[1] = 1.0;
    std::copy(inline_ts, inline_ts + n, stack_u + 2);
    m = static_cast<std::size_t>(n) + 2;
  }
  std::sort(u, u + m);
  constexpr double kMergeT = 1e-9;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < m; ++k) {
    if (kept == 0 || u[k] - u[kept - 1] > kMergeT) u[kept++] = u[k];
  }
  if (kept < 2) return;
  u[kept - 1] = 1.0;
  constexpr double kEdgeM = 1e-6;
  const auto strictly_inside = [&](double t) {
    const double x = a.x() + t * dx, y = a.y() + t * dy;
    for (std::size_t k = 0, j = nv - 1; k < nv; j = k++) {
      const Vec2 p = bld.footprint_m[k], q = bld.footprint_m[j];
      // Distance from (x, y) to the edge p-q.
      const double ex = q.x() - p.x(), ey = q.y() - p.y();
      const double len2 = ex * ex + ey * ey;
      double f = len2 > 0 ? ((x - p.x()) * ex + (y - p.y()) * ey) / len2 : 0.0;
      f = std::clamp(f, 0.0, 1.0);
      const double cx = p.x() + f * ex - x, cy = p.y() + f * ey - y;
      if (cx * cx + cy * cy <= kEdgeM * kEdgeM) return false;
    }
    return world::InFootprint(bld, Vec2(x, y));
  };
  const double h = bld.roof_m();
  const auto below = [&](double t) { return a.z() + t * dz < h; };
  // Length of [t0, t1] where the ray is below the roof.
  const auto below_len = [&](double t0, double t1) {
    double lo = t0, hi = t1;
    if (dz == 0.0) {
      if (a.z() >= h) return 0.0;
    } else {
      const double t_roof = (h - a.z()) / dz;  // where z(t) = h
      if (dz > 0)
        hi = std::min(hi, t_roof);
      else
        lo = std::max(lo, t_roof);
    }
    return hi > lo ? (hi - lo) * length_m : 0.0;
  };
  bool prev_inside = false;
  for (std::size_t k = 0; k + 1 < kept; ++k) {
    const bool inside = strictly_inside(0.5 * (u[k] + u[k + 1]));
    if (k > 0 && inside != prev_inside && below(u[k])) ++out.walls;
    if (inside) out.inside_m += below_len(u[k], u[k + 1]);
    prev_inside = inside;
  }
}

Obstruction Buildings::Trace(const Vec3& a, const Vec3& b) const {
  return TraceUntil(a, b, nullptr, INFINITY, visits_);
}

Obstruction Buildings::TraceUntil(const Vec3& a, const Vec3& b, const BuildingParams* params,
                                  double stop_db, Visits& visits) const {
  Obstruction out;
  bool stopped = false;
  if (buildings_.empty() || std::min(a.z(), b.z()) >= max_height_m_) return out;
  const double length_m = (a - b).norm();
  std::vector<std::uint32_t>& stamp = visits.stamp;
  if (stamp.size() != buildings_.size()) {
    stamp.assign(buildings_.size(), 0);
    visits.search = 0;
  }
  if (++visits.search == 0) {
    std::fill(stamp.begin(), stamp.end(), 0);
    visits.search = 1;
  }
  const std::uint32_t search = visits.search;
  // Visit exactly the grid cells the 2-D segment passes (Amanatides & Woo);
  // a building the segment crosses overlaps one of them.
  const double dz = b.z() - a.z();
  const int cells_x = grid_.cells_x(), cells_y = grid_.cells_y();
  const auto visit = [&](int x, int y, double t0, double t1) {
    if (stopped || x < 0 || y < 0 || x >= cells_x || y >= cells_y) return;
    const std::size_t c = static_cast<std::size_t>(y) * cells_x + x;
    // Skip a cell whose tallest building is below the ray over the cell.
    if (std::min(a.z() + t0 * dz, a.z() + t1 * dz) >= cell_max_height_[c]) return;
    for (const std::uint32_t i : grid_.Items(x, y)) {
      if (stamp[i] == search) continue;
      stamp[i] = search;
      TraceOne(i, a, b, length_m, out);
      if (params != nullptr &&
          params->wall_loss_db * out.walls + params->inside_loss_db_per_m * out.inside_m >
              stop_db) {
        stopped = true;
        return;
      }
    }
  };
  // The segment in cell units from the grid's corner.
  const Vec2& origin = grid_.origin();
  const double cell_m = grid_.cell_m();
  const double ax = (a.x() - origin.x()) / cell_m, ay = (a.y() - origin.y()) / cell_m;
  const double bx = (b.x() - origin.x()) / cell_m, by = (b.y() - origin.y()) / cell_m;
  int cx = static_cast<int>(std::floor(ax)), cy = static_cast<int>(std::floor(ay));
  const int ex = static_cast<int>(std::floor(bx)), ey = static_cast<int>(std::floor(by));
  const double ddx = bx - ax, ddy = by - ay;
  const int sx = ddx > 0 ? 1 : -1, sy = ddy > 0 ? 1 : -1;
  const double inv_x = ddx != 0 ? std::abs(1.0 / ddx) : INFINITY;
  const double inv_y = ddy != 0 ? std::abs(1.0 / ddy) : INFINITY;
  double t_max_x = ddx != 0 ? (ddx > 0 ? (cx + 1 - ax) : (ax - cx)) * inv_x : INFINITY;
  double t_max_y = ddy != 0 ? (ddy > 0 ? (cy + 1 - ay) : (ay - cy)) * inv_y : INFINITY;
  const int max_steps = std::abs(ex - cx) + std::abs(ey - cy) + 2;
  // Cells are entered at t_in and left at min(t_max_x, t_max_y) (clamped to
  // [0, 1]); the height test uses that parameter range, widened by a margin.
  constexpr double kSlack = 1e-9;
  double t_in = 0.0;
  const auto exit_t = [&]() { return std::min(1.0, std::min(t_max_x, t_max_y)); };
  visit(cx, cy, 0.0, std::min(1.0, exit_t() + kSlack));
  for (int step = 0; step < max_steps && !stopped && (cx != ex || cy != ey); ++step) {
    if (t_max_x < t_max_y) {
      t_in = t_max_x;
      cx += sx;
      t_max_x += inv_x;
    } else if (t_max_y < t_max_x) {
      t_in = t_max_y;
      cy += sy;
      t_max_y += inv_y;
    } else {  // through a corner: visit both side cells too
      t_in = t_max_x;
      visit(cx + sx, cy, std::max(0.0, t_in - kSlack), std::min(1.0, t_in + kSlack));
      visit(cx, cy + sy, std::max(0.0, t_in - kSlack), std::min(1.0, t_in + kSlack));
      cx += sx;
      cy += sy;
      t_max_x += inv_x;
      t_max_y += inv_y;
    }
    visit(cx, cy, std::max(0.0, std::min(1.0, t_in) - kSlack), std::min(1.0, exit_t() + kSlack));
  }
  return out;
}

double Buildings::LossDb(const Vec3& a, const Vec3& b, const BuildingParams& params, double stop_db,
                         Visits* visits) const {
  const Obstruction o = TraceUntil(a, b, std::isfinite(stop_db) ? &params : nullptr, stop_db,
                                   visits != nullptr ? *visits : visits_);
  return params.wall_loss_db * o.walls + params.inside_loss_db_per_m * o.inside_m;
}

}  // namespace swarmsim::netsim
