// A formation of separate groups around a centre UAV (thesis §6.3, Fig. 6.1):
// the air formation that provokes a swarm split-up. The centre UAV (the
// MUSCOP master) hears every group; the groups, far apart, do not hear each
// other, so when the centre UAV fails each group goes on as its own swarm.
#pragma once

#include <vector>

#include "swarmsim/formation/formation.h"

namespace swarmsim::formation {

// Positions of `params.count` UAVs: index 0 alone at params.centre; the other
// count − 1 in `groups` groups (sizes differing by at most one, the larger
// first), each laid out with params.shape and params.min_distance_m, its own
// index 0 at `group_distance_m` from the centre, at angle heading + 2πg/groups,
// its local x axis pointing away from the centre. With groups == 1 and
// group_distance_m == 0 it is MakeFormation(params). Throws std::invalid_argument
// if groups < 1, groups > count − 1 (for groups > 1), or two positions would
// come closer than params.min_distance_m.
std::vector<Vec3> MakeGroupedFormation(const FormationParams& params, int groups,
                                       double group_distance_m);

}  // namespace swarmsim::formation
