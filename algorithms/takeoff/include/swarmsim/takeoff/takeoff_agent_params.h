// The parameters of `module: takeoff` (scenario `modules[i].params`), declared once:
// the struct every take-off agent uses and the table that binds, checks and
// documents it.
#pragma once

#include <string>

#include "swarmsim/assignment/assignment.h"
#include "swarmsim/core/params.h"
#include "swarmsim/core/time.h"
#include "swarmsim/formation/formation.h"
#include "swarmsim/takeoff/plan.h"

namespace swarmsim::takeoff {

/// Parameters of the take-off module. The table binds every member but `uav_count`
/// and `air.seed` (the scenario's), `arrival_tolerance_m` and `done_broadcast_ns`.
struct TakeoffAgentParams {
  int uav_count = 1;  ///< swarm size (from `uavs.count`)
  /// Air formation: shape, spacing, altitude (centre and count set by the master).
  formation::FormationParams air{.min_distance_m = 20.0, .altitude_m = 30.0};
  double heading_deg = 0.0;  ///< formation axis, counter-clockwise from east [deg]
  int air_groups = 1;        ///< > 1: the centre slot alone, the rest in this many groups (§6.3)
  double air_group_distance_m = 100.0;  ///< air_groups > 1: distance of each group [m]
  assignment::Method assignment = assignment::Method::kKuhnMunkres;  ///< slot assignment
  TakeoffParams plan;                          ///< procedure, paths, detector, batching
  double speed_mps = 5.0;                      ///< go-to speed of the diagonal and final legs [m/s]
  double arrival_tolerance_m = 1.5;            ///< estimate this close to a vertex = reached [m]
  TimeNs beacon_period_ns = 200 * kNsPerMs;    ///< repetition period of every message [ns]
  TimeNs discovery_timeout_ns = 20 * kNsPerS;  ///< plan with whoever was heard after this [ns]
  TimeNs done_broadcast_ns = 2 * kNsPerS;      ///< master repeats DONE this long [ns]
  std::string next_module;                     ///< module the UAVs are handed to ("" = none)
};

/// The declaration of TakeoffAgentParams (keys, ranges, docs).
const params::Table<TakeoffAgentParams>& TakeoffAgentTable();

}  // namespace swarmsim::takeoff
