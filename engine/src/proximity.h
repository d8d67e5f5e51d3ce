// Close-pair search with a uniform spatial grid (sorted cell keys, hashed
// columns): O(N log N) per evaluation (the sort), so near-miss checks scale to thousands of UAVs.
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::engine {

struct ClosePair {
  int a = 0, b = 0;         // UAV indices, a < b
  double distance_m = 0.0;  // centre distance
};

// Finds every pair (a < b) of active points closer than `distance_m`, sorted
// by (a, b). `scratch` is reused between calls.
class ProximityGrid {
 public:
  void FindPairs(const std::vector<Vec3>& points, const std::vector<std::uint8_t>& active,
                 double distance_m, std::vector<ClosePair>& out);

 private:
  struct ColumnRange {
    std::uint64_t column;  // (x, y) cell key
    int begin, end;        // range in cells_
  };
  std::vector<std::pair<std::uint64_t, int>> cells_;  // (cell key, point) sorted
  std::vector<ColumnRange> columns_;                  // occupied columns in key order
  std::vector<int> slots_;  // open-addressing hash: column -> index in columns_
};

}  // namespace swarmsim::engine
