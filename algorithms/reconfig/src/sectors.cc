#include "swarmsim/reconfig/sectors.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace swarmsim::reconfig {

int SectorOf(const Vec3& start, const Vec3& target, int sectors) {
  if (sectors < 1)
    throw std::invalid_argument("sectors: " + std::to_string(sectors) + " is not > 0");
  double alpha = std::atan2(target.y() - start.y(), target.x() - start.x());
  if (alpha < 0) alpha += 2.0 * std::numbers::pi;
  const double width = 2.0 * std::numbers::pi / sectors;
  // The pseudocode's scan, so that boundaries fall exactly where it puts them.
  for (int i = 0; i < sectors; ++i) {
    if (i * width <= alpha && alpha < (i + 1) * width) return i;
  }
  return 0;
}

std::vector<int> Sectors(std::span<const Vec3> start, std::span<const Vec3> target, int sectors) {
  if (start.size() != target.size()) {
    throw std::invalid_argument("sectors: " + std::to_string(start.size()) +
                                " start positions but " + std::to_string(target.size()) +
                                " targets");
  }
  std::vector<int> out;
  out.reserve(start.size());
  for (std::size_t i = 0; i < start.size(); ++i)
    out.push_back(SectorOf(start[i], target[i], sectors));
  return out;
}

double LayerOffset(int sector, double sector_offset_m) { return (sector + 1) * sector_offset_m; }

}  // namespace swarmsim::reconfig
