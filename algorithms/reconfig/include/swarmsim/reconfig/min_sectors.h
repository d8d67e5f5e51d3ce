// The smallest number of direction sectors that makes a reconfiguration free
// of potential collisions (thesis §7.1.2, Figs. 7.3 and 7.4).
//
// Bus: none (library only).
#pragma once

#include <span>

#include "swarmsim/reconfig/encounters.h"

namespace swarmsim::reconfig {

// Smallest sectors in [1, max_sectors] for which approach D (`params.approach`
// and `params.sectors` are overridden) from `start` to `slots` has no pair
// closer than `threshold_m` under `motion`; −1 if none up to max_sectors.
int MinSectorsCollisionFree(std::span<const Vec3> start, std::span<const Vec3> slots,
                            ReconfigParams params, const MotionParams& motion, double threshold_m,
                            int max_sectors);

}  // namespace swarmsim::reconfig
