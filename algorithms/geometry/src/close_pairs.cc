#include "swarmsim/geometry/close_pairs.h"

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>

#include "swarmsim/geometry/segment_distance.h"

namespace swarmsim::geometry {
namespace {

// Axis-aligned box of one segment, inflated by nothing (threshold applied in
// the tests).
struct SegmentBox {
  double lo[3];  // minimum corner, m
  double hi[3];  // maximum corner, m
  Vec3 p0;       // first vertex
  Vec3 p1;       // second vertex
  int path;      // owning path index
};

// The number of paths of `vertices_per_path` vertices that `vertices` holds; aborts if
// they do not form whole paths of at least 2 vertices.
int PathCount(std::span<const Vec3> vertices, int vertices_per_path) {
  if (vertices_per_path < 2 || vertices.size() % static_cast<std::size_t>(vertices_per_path) != 0) {
    std::fprintf(stderr, "ClosePathPairs: %zu vertices do not form paths of %d vertices\n",
                 vertices.size(), vertices_per_path);
    std::abort();
  }
  return static_cast<int>(vertices.size()) / vertices_per_path;
}

// The box of every segment of every path, path after path.
std::vector<SegmentBox> SegmentBoxes(std::span<const Vec3> vertices, int vertices_per_path) {
  const int v = vertices_per_path;
  const int n = PathCount(vertices, v);
  std::vector<SegmentBox> boxes;
  boxes.reserve(static_cast<std::size_t>(n) * (v - 1));
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i + 1 < v; ++i) {
      const Vec3& a = vertices[k * v + i];
      const Vec3& b = vertices[k * v + i + 1];
      boxes.push_back({{std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::min(a.z(), b.z())},
                       {std::max(a.x(), b.x()), std::max(a.y(), b.y()), std::max(a.z(), b.z())},
                       a,
                       b,
                       k});
    }
  }
  return boxes;
}

// The sweep axis: the horizontal axis (0 or 1) with the smaller mean extent (boxes
// inflated by the threshold) relative to the spread of the boxes.
int SweepAxis(const std::vector<SegmentBox>& boxes, double threshold_m) {
  double score[2];
  for (int ax = 0; ax < 2; ++ax) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    double extent = 0.0;
    for (const SegmentBox& bx : boxes) {
      lo = std::min(lo, bx.lo[ax]);
      hi = std::max(hi, bx.hi[ax]);
      extent += bx.hi[ax] - bx.lo[ax] + threshold_m;
    }
    score[ax] = extent / std::max(hi - lo, 1e-9);
  }
  return score[1] < score[0] ? 1 : 0;
}

// Sorts by (a, b) and keeps one entry per pair with the smallest distance.
std::vector<PathPair> Merge(std::vector<PathPair> pairs) {
  std::sort(pairs.begin(), pairs.end(), [](const PathPair& l, const PathPair& r) {
    if (l.a != r.a) return l.a < r.a;
    if (l.b != r.b) return l.b < r.b;
    return l.distance_m < r.distance_m;
  });
  std::vector<PathPair> out;
  out.reserve(pairs.size());
  for (const PathPair& p : pairs) {
    if (out.empty() || out.back().a != p.a || out.back().b != p.b) out.push_back(p);
  }
  return out;
}

}  // namespace

double PolylineDistance(const Vec3* p, const Vec3* q, int count) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i + 1 < count; ++i) {
    for (int j = 0; j + 1 < count; ++j) {
      best = std::min(best, SegmentDistance(p[i], p[i + 1], q[j], q[j + 1]));
    }
  }
  return best;
}

std::vector<PathPair> ClosePathPairsNaive(std::span<const Vec3> vertices, int vertices_per_path,
                                          double threshold_m) {
  const int v = vertices_per_path;
  const int n = PathCount(vertices, v);
  std::vector<PathPair> out;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const double d = PolylineDistance(&vertices[a * v], &vertices[b * v], v);
      if (d < threshold_m) out.push_back({a, b, d});
    }
  }
  return out;
}

// Sweep and prune: segment boxes sorted by their lower bound on the sweep
// axis (the horizontal axis along which boxes are shortest relative to the
// spread of the swarm); a pair is tested exactly only when the boxes,
// inflated by the threshold, overlap on all three axes. Pruning only drops
// pairs whose boxes are ≥ threshold apart, so the result equals the naive one.
std::vector<PathPair> ClosePathPairs(std::span<const Vec3> vertices, int vertices_per_path,
                                     double threshold_m) {
  const std::vector<SegmentBox> boxes = SegmentBoxes(vertices, vertices_per_path);
  if (boxes.empty()) return {};
  const int axis = SweepAxis(boxes, threshold_m);
  const int ax1 = 1 - axis;
  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int l, int r) {
    if (boxes[l].lo[axis] != boxes[r].lo[axis]) return boxes[l].lo[axis] < boxes[r].lo[axis];
    return l < r;
  });
  std::vector<SegmentBox> sorted;
  sorted.reserve(boxes.size());
  for (int i : order) sorted.push_back(boxes[i]);

  std::vector<PathPair> found;
  const std::size_t m = sorted.size();
  for (std::size_t i = 0; i < m; ++i) {
    const SegmentBox& bi = sorted[i];
    const double reach = bi.hi[axis] + threshold_m;
    const double lo1 = bi.lo[ax1] - threshold_m;
    const double hi1 = bi.hi[ax1] + threshold_m;
    const double lo2 = bi.lo[2] - threshold_m;
    const double hi2 = bi.hi[2] + threshold_m;
    for (std::size_t j = i + 1; j < m && sorted[j].lo[axis] <= reach; ++j) {
      const SegmentBox& bj = sorted[j];
      if (bj.lo[ax1] > hi1 || bj.hi[ax1] < lo1 || bj.lo[2] > hi2 || bj.hi[2] < lo2) continue;
      if (bj.path == bi.path) continue;
      // Lower path's segment first, so the bits equal PolylineDistance's.
      const double d = bi.path < bj.path ? SegmentDistance(bi.p0, bi.p1, bj.p0, bj.p1)
                                         : SegmentDistance(bj.p0, bj.p1, bi.p0, bi.p1);
      if (d < threshold_m) {
        found.push_back({std::min(bi.path, bj.path), std::max(bi.path, bj.path), d});
      }
    }
  }
  return Merge(std::move(found));
}

}  // namespace swarmsim::geometry
