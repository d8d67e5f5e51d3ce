// All pairs of polylines (flight paths) that come closer than a threshold,
// found exactly: a sweep over segment bounding boxes prunes, the exact
// segment–segment distance decides.
#pragma once

#include <span>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::geometry {

// Two paths closer than the threshold, a < b.
struct PathPair {
  int a = 0;                // index of the first path
  int b = 0;                // index of the second path, b > a
  double distance_m = 0.0;  // exact minimum distance between the two paths, m
};

// Every pair of paths whose exact minimum distance is < threshold_m.
// `vertices` holds the paths one after the other, `vertices_per_path` (≥ 2)
// vertices each, so path k is the polyline vertices[k·v .. k·v + v − 1].
// Result sorted by (a, b); independent of thread or hash order.
std::vector<PathPair> ClosePathPairs(std::span<const Vec3> vertices, int vertices_per_path,
                                     double threshold_m);

// The same result by testing every pair of paths without pruning: O(n²·v²).
// Reference for tests and benchmarks.
std::vector<PathPair> ClosePathPairsNaive(std::span<const Vec3> vertices, int vertices_per_path,
                                          double threshold_m);

// Exact minimum distance between two polylines of `count` vertices each, m.
double PolylineDistance(const Vec3* p, const Vec3* q, int count);

}  // namespace swarmsim::geometry
