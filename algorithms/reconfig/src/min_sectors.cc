#include "swarmsim/reconfig/min_sectors.h"

namespace swarmsim::reconfig {

int MinSectorsCollisionFree(std::span<const Vec3> start, std::span<const Vec3> slots,
                            ReconfigParams params, const MotionParams& motion, double threshold_m,
                            int max_sectors) {
  params.approach = Approach::kD;
  for (int sectors = 1; sectors <= max_sectors; ++sectors) {
    params.sectors = sectors;
    const auto plan = PlanReconfiguration(start, slots, params);
    const auto way = StageWaypoints(start, plan);
    if (StageEncounters(way, motion, threshold_m).potential_collisions == 0) return sectors;
  }
  return -1;
}

}  // namespace swarmsim::reconfig
