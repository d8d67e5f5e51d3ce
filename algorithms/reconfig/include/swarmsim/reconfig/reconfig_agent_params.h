// The parameters of `module: reconfig` (scenario `modules[i].params`), declared once:
// the struct every reconfiguration agent uses and the table that binds, checks and
// documents it.
#pragma once

#include <string>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/params.h"
#include "swarmsim/core/time.h"
#include "swarmsim/formation/formation.h"
#include "swarmsim/reconfig/plan.h"

namespace swarmsim::reconfig {

/// What starts the master's analysis.
enum class Trigger {
  kTime,     ///< "time": at trigger_time_s
  kCommand,  ///< "command": also not before a "reconfigure" command on the bus
};
/// Names of Trigger: "time", "command".
const EnumTable<Trigger>& TriggerNames();

/// Parameters of the reconfiguration module. The table binds every member but
/// `uav_count`, `plan.seed` (the scenario's) and `done_broadcast_ns`.
struct ReconfigAgentParams {
  int uav_count = 1;                                 ///< swarm size (from `uavs.count`)
  formation::Shape shape = formation::Shape::kMesh;  ///< the new formation
  double spacing_m = 10.0;                           ///< its minimum spacing [m]
  double heading_deg = 0.0;                  ///< its axis, counter-clockwise from east [deg]
  ReconfigParams plan;                       ///< approach, sectors, layer step, random seed
  double speed_mps = 5.0;                    ///< Move_XY speed [m/s]
  double vertical_speed_mps = 2.0;           ///< Move_Z, Move_Z_Initial speed [m/s]
  double arrival_tolerance_m = 1.0;          ///< estimate this close to a target = reached [m]
  double collision_distance_m = 5.0;         ///< planned pairs closer than this are counted [m]
  TimeNs beacon_period_ns = 200 * kNsPerMs;  ///< repetition period of every message [ns]
  TimeNs trigger_ns = 0;                     ///< the master plans no earlier than this time [ns]
  Trigger trigger = Trigger::kTime;          ///< command: also wait for the bus command
  TimeNs done_broadcast_ns = 2 * kNsPerS;    ///< Stage 4 is repeated this long; then all leave
  std::string next_module;                   ///< module the UAVs are handed to ("" = land)
};

/// The declaration of ReconfigAgentParams (keys, ranges, docs).
const params::Table<ReconfigAgentParams>& ReconfigAgentTable();

}  // namespace swarmsim::reconfig
