// The scenario's `uavs:` section: how many UAVs and where they stand before take-off.
// Resolving a scenario computes every UAV's ground position from the layout and
// writes it to `uavs.positions_m`, so that every participant reads the same
// positions (scenario::Scenario::initial_positions) and none recomputes them.
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/core/params.h"
#include "swarmsim/formation/formation.h"
#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::formation {

/// Ground layouts a scenario may ask for.
enum class GroundLayout {
  kGrid,    ///< rows from the south-west corner, ceil(sqrt(n)) columns, centred
  kLine,    ///< one row along east, centred
  kLinear,  ///< formation shapes (ArduSim's rules, docs/algorithms-planning.md)
  kCircle,
  kMatrix,
  kMesh,
  kRandom,
  kTwoClusters,  ///< thesis Fig. 4.11: a large and a small cluster far apart
};
/// Names of GroundLayout: "grid", "line", "linear", ..., "two_clusters".
const EnumTable<GroundLayout>& GroundLayoutNames();

/// `uavs.clusters`: the second, smaller cluster of `two_clusters`.
struct ClusterParams {
  int small_count = 5;           ///< UAVs in the small cluster (the last ids)
  Shape shape = Shape::kMatrix;  ///< layout inside each cluster
  double separation_m = 500.0;   ///< distance between the two cluster centres [m]
};

/// `uavs:`.
struct GroundLayoutParams {
  int count = 10;                             ///< number of UAVs
  GroundLayout layout = GroundLayout::kGrid;  ///< ground layout before take-off
  double spacing_m = 10.0;                    ///< neighbour distance (shapes: minimum) [m]
  Vec3 center_m = Vec3::Zero();               ///< centre of the layout, ENU [m]
  double heading_deg = 0.0;                   ///< layout axis, CCW from east [deg]
  ClusterParams clusters;                     ///< two_clusters only
  std::vector<Vec3> positions_m;              ///< every UAV's position, by id; computed
                                              ///< from the layout when empty
};

/// The declaration of `uavs:`.
const params::Table<GroundLayoutParams>& UavsTable();

/// The ground positions of `params` by UAV id, ENU [m] (z = center_m's z); `random`
/// layouts draw from the run's stream for ground layouts (`seed`). Throws
/// std::invalid_argument "uavs.<key>: problem" when the layout cannot be built.
std::vector<Vec3> GroundPositions(const GroundLayoutParams& params, std::uint64_t seed);

/// The resolver of `uavs.positions_m`: computes it from the layout when it is empty,
/// checks its length when the scenario gives it.
void ResolveGroundPositions(scenario::CheckContext& context);

}  // namespace swarmsim::formation
