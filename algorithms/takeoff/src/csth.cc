#include "csth.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::takeoff::detail {
namespace {

// Consecutive samples of one path with their bounding box.
struct Block {
  std::size_t begin, end;  // sample index range
  Vec3 lo, hi;             // bounding box, m
};

// Sampled points of every path as structure of arrays, path k in
// [offset[k], offset[k + 1]), cut into blocks (one block per path when the
// box prefilter is off) — path k's blocks are blocks[block_offset[k] ..
// block_offset[k + 1]).
struct Samples {
  std::vector<double> x, y, z;            // m
  std::vector<std::size_t> offset;        // first sample of each path; offset[n] = total
  std::vector<Block> blocks;              // sample blocks of all paths
  std::vector<std::size_t> block_offset;  // first block of each path
};

constexpr std::size_t kBlock = 32;  // samples per block with the box prefilter

Samples SampleAll(std::span<const FlightPath> paths, double granularity_m, bool with_vertices,
                  bool blocks) {
  Samples s;
  s.offset.push_back(0);
  s.block_offset.push_back(0);
  for (const FlightPath& p : paths) {
    for (const Vec3& q : SamplePath(p, granularity_m, with_vertices)) {
      s.x.push_back(q.x());
      s.y.push_back(q.y());
      s.z.push_back(q.z());
    }
    const std::size_t b = s.offset.back(), e = s.x.size();
    const std::size_t step = blocks ? kBlock : std::max<std::size_t>(e - b, 1);
    for (std::size_t k = b; k < e; k += step) {
      Block blk{k, std::min(e, k + step), Vec3::Constant(1e300), Vec3::Constant(-1e300)};
      for (std::size_t q = blk.begin; q < blk.end; ++q) {
        const Vec3 v(s.x[q], s.y[q], s.z[q]);
        blk.lo = blk.lo.cwiseMin(v);
        blk.hi = blk.hi.cwiseMax(v);
      }
      s.blocks.push_back(blk);
    }
    s.offset.push_back(e);
    s.block_offset.push_back(s.blocks.size());
  }
  return s;
}

// Gap between [lo1, hi1] and [lo2, hi2], ≥ 0.
double Gap(double lo1, double hi1, double lo2, double hi2) {
  return std::max({0.0, lo2 - hi1, lo1 - hi2});
}

// Squared distance between two blocks' boxes, m²: a lower bound on the
// distance of any two of their samples.
double BoxGap2(const Block& a, const Block& b) {
  const double gx = Gap(a.lo.x(), a.hi.x(), b.lo.x(), b.hi.x());
  const double gy = Gap(a.lo.y(), a.hi.y(), b.lo.y(), b.hi.y());
  const double gz = Gap(a.lo.z(), a.hi.z(), b.lo.z(), b.hi.z());
  return gx * gx + gy * gy + gz * gz;
}

// True if some sample in [lo, hi) is within √safety2 of (px, py, pz): a min
// reduction over the whole block, without an early exit inside. (GCC vectorises
// it only under -ffinite-math-only -fno-signed-zeros, which this file is built
// with in every build type: squared distances are finite and never -0, so the
// minimum does not depend on the order.)
bool AnyWithin(const Samples& s, std::size_t lo, std::size_t hi, double px, double py, double pz,
               double safety2) {
  const double* x = s.x.data();
  const double* y = s.y.data();
  const double* z = s.z.data();
  double best = 1e300;
  for (std::size_t q = lo; q < hi; ++q) {
    const double dx = x[q] - px, dy = y[q] - py, dz = z[q] - pz;
    const double d2 = dx * dx + dy * dy + dz * dz;
    best = d2 < best ? d2 : best;
  }
  return best <= safety2;
}

// Algorithm 5.4 (DTD) for one pair: both UAVs displaced once by G along
// their ground → slot direction (the thesis's `displace`); the pair is kept
// only if that first step brings them closer (d1 > d2).
bool Converging(const FlightPath& a, const FlightPath& b, double g) {
  const auto step = [g](const FlightPath& p) -> Vec3 {
    const Vec3 d = p.vertex[3] - p.vertex[0];
    const double len = d.norm();
    if (len > 0.0) return p.vertex[0] + (g / len) * d;
    return p.vertex[0];
  };
  const double d1 = (a.vertex[0] - b.vertex[0]).norm();
  const double d2 = (step(a) - step(b)).norm();
  return d1 > d2;
}

// True if some sampled point of i is ≤ √safety2 from some sampled point of
// j. With RSR only points of j within ±range in altitude are compared; z
// never decreases along a path, so that window is a contiguous index range
// (found by binary search). Block pairs whose boxes are too far apart — in
// 3-D, or in altitude under RSR — cannot hold such a point pair and are
// skipped.
bool PairConflicts(const Samples& s, int i, int j, double safety2, bool rsr, double range,
                   bool prefilter) {
  const double* z = s.z.data();
  for (std::size_t bi = s.block_offset[i]; bi < s.block_offset[i + 1]; ++bi) {
    const Block& a = s.blocks[bi];
    for (std::size_t bj = s.block_offset[j]; bj < s.block_offset[j + 1]; ++bj) {
      const Block& b = s.blocks[bj];
      if (prefilter && BoxGap2(a, b) > safety2) continue;
      if (prefilter && rsr && Gap(a.lo.z(), a.hi.z(), b.lo.z(), b.hi.z()) > range) continue;
      for (std::size_t p = a.begin; p < a.end; ++p) {
        std::size_t from = b.begin, to = b.end;
        if (rsr) {
          from = static_cast<std::size_t>(std::lower_bound(z + from, z + to, z[p] - range) - z);
          to = static_cast<std::size_t>(std::upper_bound(z + from, z + to, z[p] + range) - z);
        }
        if (from < to && AnyWithin(s, from, to, s.x[p], s.y[p], z[p], safety2)) return true;
      }
    }
  }
  return false;
}

}  // namespace

// Algorithms 5.1–5.5 with the pair loop outside the point loops: for each
// UAV i and each later UAV j (the thesis's `uncheckedUAVs`), compare the
// sampled points; the first close pair of points marks (i, j) and ends the
// comparison of that pair (the thesis: "once we have detected a collision in
// this pair we no longer need to calculate the distances between the other
// points"). Same pairs as the thesis's loop order, which visits the same
// point pairs.
//
// Conservative mode: with the vertices sampled, every path point lies within
// G/2 of a sample, and at the closest points P*, Q* the connecting vector is
// perpendicular to each segment there (or that point is a vertex, offset 0),
// so the nearest samples are ≤ √(d² + G²) apart; comparing against
// √(safety² + G²) therefore finds every pair with d < safety. Their altitude
// difference is below safety + G, hence the RSR window grows by G.
std::vector<UavPair> Csth(std::span<const FlightPath> paths, const DetectorParams& params, bool rsr,
                          bool dtd) {
  const double g = params.granularity_m;
  const Samples s = SampleAll(paths, g, params.conservative, params.box_prefilter);
  const double safety2 = params.safety_m * params.safety_m + (params.conservative ? g * g : 0.0);
  const double range = params.search_range_m + (params.conservative ? g : 0.0);
  const int n = static_cast<int>(paths.size());
  std::vector<UavPair> out;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (dtd && !Converging(paths[i], paths[j], params.granularity_m)) continue;
      if (PairConflicts(s, i, j, safety2, rsr, range, params.box_prefilter)) out.push_back({i, j});
    }
  }
  return out;
}

}  // namespace swarmsim::takeoff::detail
