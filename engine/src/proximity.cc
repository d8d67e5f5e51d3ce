// Spatial-grid close-pair search: points sorted by cell key, cell columns
// (x, y) found through an open-addressing hash, 9 columns per point.
#include "proximity.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::engine {
namespace {
constexpr std::int64_t kBias = 1 << 20;  // cell coordinates are biased to be positive, 21 bits each

std::uint64_t Key(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (static_cast<std::uint64_t>(x + kBias) << 42) |
         (static_cast<std::uint64_t>(y + kBias) << 21) | static_cast<std::uint64_t>(z + kBias);
}
std::uint64_t Column(std::uint64_t key) { return key >> 21; }
std::uint64_t HashColumn(std::uint64_t c) { return (c * 0x9e3779b97f4a7c15ULL) >> 20; }
}  // namespace

void ProximityGrid::FindPairs(const std::vector<Vec3>& pts, const std::vector<std::uint8_t>& active,
                              double d, std::vector<ClosePair>& out) {
  out.clear();
  cells_.clear();
  const double inv = 1.0 / d;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    if (!active[i]) continue;
    const auto cx = static_cast<std::int64_t>(std::floor(pts[i].x() * inv));
    const auto cy = static_cast<std::int64_t>(std::floor(pts[i].y() * inv));
    const auto cz = static_cast<std::int64_t>(std::floor(pts[i].z() * inv));
    cells_.emplace_back(Key(cx, cy, cz), i);
  }
  std::sort(cells_.begin(), cells_.end());
  // Column ranges [begin, end) in cells_, and a hash from column key to range.
  columns_.clear();
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const std::uint64_t c = Column(cells_[k].first);
    if (columns_.empty() || columns_.back().column != c)
      columns_.push_back({c, static_cast<int>(k), 0});
    columns_.back().end = static_cast<int>(k) + 1;
  }
  std::size_t cap = 16;
  while (cap < 2 * columns_.size()) cap <<= 1;
  slots_.assign(cap, -1);
  for (int c = 0; c < static_cast<int>(columns_.size()); ++c) {
    std::size_t h = HashColumn(columns_[c].column) & (cap - 1);
    while (slots_[h] >= 0) h = (h + 1) & (cap - 1);
    slots_[h] = c;
  }
  auto find = [&](std::uint64_t column) -> int {
    std::size_t h = HashColumn(column) & (cap - 1);
    while (slots_[h] >= 0) {
      if (columns_[slots_[h]].column == column) return slots_[h];
      h = (h + 1) & (cap - 1);
    }
    return -1;
  };
  const double d2 = d * d;
  for (const auto& [key, i] : cells_) {
    const std::uint64_t col = Column(key);
    const std::int64_t cz = static_cast<std::int64_t>(key & 0x1fffff);
    const std::uint64_t cx = col >> 21, cy = col & 0x1fffff;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const int c = find(((cx + dx) << 21) | (cy + dy));
        if (c < 0) continue;
        for (int k = columns_[c].begin; k < columns_[c].end; ++k) {
          const std::int64_t z = static_cast<std::int64_t>(cells_[k].first & 0x1fffff);
          if (z < cz - 1) continue;
          if (z > cz + 1) break;
          const int j = cells_[k].second;
          if (j <= i) continue;
          const double ex = pts[j].x() - pts[i].x(), ey = pts[j].y() - pts[i].y(),
                       ez = pts[j].z() - pts[i].z();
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
