// The take-off plan (thesis §5.1): which UAVs start when, for the
// sequential, fast-sequential and semi-simultaneous procedures. Pure: the
// agents execute the plan; the caller measures planning CPU time.
//
// Bus: none here (library only).
#pragma once

#include <span>
#include <vector>

#include "swarmsim/takeoff/batches.h"
#include "swarmsim/takeoff/conflicts.h"
#include "swarmsim/takeoff/flight_path.h"

namespace swarmsim::takeoff {

// Take-off procedures.
enum class Procedure {
  kSequential,        // one UAV at a time, the next when the previous is in its slot
  kFastSequential,    // one at a time, the next when the previous has reached SA1
  kSemiSimultaneous,  // conflict-free batches, the next when the whole batch is in its slots
};

// When a step of the plan may start.
enum class Release {
  kPreviousArrived,  // every UAV of the previous step is in its slot
  kPreviousAtSa1,    // the previous step's UAV has finished its first vertical climb
};

// Parameters of the planner.
struct TakeoffParams {
  Procedure procedure = Procedure::kSemiSimultaneous;  // procedure
  PathParams path{};                                   // SA1 / SA2 of every path
  DetectorParams detector{};                           // conflict detection (semi-simultaneous)
  BatchMethod batching = BatchMethod::kBest;           // grouping (semi-simultaneous)
  int master_uav = -1;  // sequential procedures: this UAV goes last (thesis §5.1.1);
                        // −1: none
};

// The plan the agents execute.
struct TakeoffPlan {
  Procedure procedure = Procedure::kSemiSimultaneous;  // procedure planned
  Release release = Release::kPreviousArrived;         // when step k+1 may start
  std::vector<std::vector<int>> steps;  // UAVs that start together, in order; each UAV once
  std::vector<FlightPath> paths;        // paths[uav]
  std::vector<UavPair> conflicts;       // conflicting pairs (semi-simultaneous; else empty)
  Batching batching;                    // grouping details (semi-simultaneous)
};

// Plans the take-off of UAV i from ground[i] to air[slot_of_uav[i]].
// Sequential procedures order UAVs by descending path length (ties: lower
// id), master last. Throws std::invalid_argument on bad input (sizes,
// positions, slot indices, path heights, detector parameters, master id).
TakeoffPlan PlanTakeoff(std::span<const Vec3> ground, std::span<const Vec3> air,
                        std::span<const int> slot_of_uav, const TakeoffParams& params);

// The master: the UAV closest (3-D distance) to the
// mean of the ground positions, ties to the lower id (thesis §5.1, §6.2).
// Throws std::invalid_argument if ground is empty or a position fails
// geometry::CheckPositions.
int MasterUav(std::span<const Vec3> ground);

// UAVs ordered by distance to the mean of the ground positions, nearest
// first, ties by id: the master-candidate order handed to the next phase.
std::vector<int> MasterCandidates(std::span<const Vec3> ground);

// The names used in scenario files: "sequential", "fast_sequential", "semi_simultaneous".
const EnumTable<Procedure>& ProcedureNames();

}  // namespace swarmsim::takeoff
