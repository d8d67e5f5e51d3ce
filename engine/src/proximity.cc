// Spatial-grid close-pair search.
#include "proximity.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::engine {
namespace {
constexpr std::int64_t kBias = 1 << 20;  // cell coordinates are biased to be positive, 21 bits each

std::uint64_t Key(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (static_cast<std::uint64_t>(x + kBias) << 42) | (static_cast<std::uint64_t>(y + kBias) << 21) |
         static_cast<std::uint64_t>(z + kBias);
}
}  // namespace

void ProximityGrid::FindPairs(const std::vector<Vec3>& pts, const std::vector<std::uint8_t>& active,
                              double d, std::vector<ClosePair>& out) {
  out.clear();
  cells_.clear();
  const double inv = 1.0 / d;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    if (!active[i]) continue;
    const auto cx = static_cast<std::int64_t>(std::floor(pts[i].x * inv));
    const auto cy = static_cast<std::int64_t>(std::floor(pts[i].y * inv));
    const auto cz = static_cast<std::int64_t>(std::floor(pts[i].z * inv));
    cells_.emplace_back(Key(cx, cy, cz), i);
  }
  std::sort(cells_.begin(), cells_.end());
  const double d2 = d * d;
  for (const auto& [key, i] : cells_) {
    const std::int64_t cx = static_cast<std::int64_t>(key >> 42) - kBias;
    const std::int64_t cy = static_cast<std::int64_t>((key >> 21) & 0x1fffff) - kBias;
    const std::int64_t cz = static_cast<std::int64_t>(key & 0x1fffff) - kBias;
    // Cells (x, y, z-1..z+1) are contiguous in key order: one search per (dx, dy).
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
          const std::uint64_t k_lo = Key(cx + dx, cy + dy, cz - 1);
          const std::uint64_t k_hi = Key(cx + dx, cy + dy, cz + 1);
          auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_pair(k_lo, -1));
          for (; it != cells_.end() && it->first <= k_hi; ++it) {
            const int j = it->second;
            if (j <= i) continue;
            const double ex = pts[j].x - pts[i].x, ey = pts[j].y - pts[i].y, ez = pts[j].z - pts[i].z;
            const double r2 = ex * ex + ey * ey + ez * ez;
            if (r2 < d2) out.push_back({i, j, std::sqrt(r2)});
          }
        }
  }
  std::sort(out.begin(), out.end(), [](const ClosePair& p, const ClosePair& q) {
    return p.a != q.a ? p.a < q.a : p.b < q.b;
  });
}

}  // namespace swarmsim::engine
