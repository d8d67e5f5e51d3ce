// The UAVs' start positions on the ground, from `uavs:` of a resolved
// scenario. The engine is the only consumer of start positions, so the
// formation-shaped layouts are computed here, with the formation library
// (the scenario library sits below the algorithm libraries and cannot depend
// on them). `grid` and `line` come from scenario::InitialPositions.
#pragma once

#include <array>
#include <vector>

#include "swarmsim/scenario/scenario.h"

namespace swarmsim::engine {

/// Ground positions by UAV id, ENU m (z = uavs.center_m's z), for every
/// `uavs.layout`:
/// - `grid`, `line`: scenario::InitialPositions;
/// - `linear`, `circle`, `matrix`, `mesh`, `random`: formation::MakeFormation
///   with min distance `spacing_m`, centre `center_m`, heading `heading_deg`;
///   `random` draws from its own stream derived from the scenario seed;
/// - `two_clusters`: formation::MakeTwoClusters, the large cluster
///   (count − clusters.small_count UAVs, the first ids) and the small one
///   `clusters.separation_m` apart along the heading, `center_m` between them.
/// Throws std::invalid_argument (`<file>: uavs.<key>: ...`) if the layout's
/// parameters are inconsistent (small cluster not smaller than the swarm,
/// clusters overlapping).
std::vector<std::array<double, 3>> GroundPositionsFromScenario(const scenario::Scenario& scenario);

}  // namespace swarmsim::engine
