// The analysis phase of the mid-air reconfiguration (thesis §7.1.1): the
// master assigns every UAV a slot of the new formation and, with altitude
// layers, the layer of its direction sector. The four approaches of §7.1.2:
//   A random slots, one altitude      B random slots, altitude layers
//   C KMA slots, one altitude         D KMA slots, altitude layers (the proposal)
// The mobility phase then moves every UAV through three stages, all UAVs
// together, a stage starting when every UAV finished the previous one:
//   Move_Z (to the layer), Move_XY (to the slot), Move_Z_Initial (back down).
//
// Bus: none (library only).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::reconfig {

// The approaches of thesis §7.1.2.
enum class Approach { kA, kB, kC, kD };

// True for C and D: slots by the exact minimum-total-distance assignment (KMA).
bool IntelligentPositions(Approach approach);
// True for B and D: each direction sector flies Move_XY at its own altitude.
bool AltitudeLayers(Approach approach);
// The names used in scenario files: "A", "B", "C", "D".
const EnumTable<Approach>& ApproachNames();

// Parameters of a reconfiguration.
struct ReconfigParams {
  Approach approach = Approach::kD;  // how slots and altitudes are chosen
  int sectors = 3;                   // direction sectors (layers), ≥ 1 (thesis: 3)
  double sector_offset_m = 5.0;      // altitude step between layers, m, > 0 (thesis: 5 m)
  std::uint64_t seed = 0;        // A, B: the random assignment's seed is RandomStream::Key(seed,
                                 // kPlanning, PlanningPurpose::kReconfigSlots)
  double position_grid_m = 1.0;  // C, D: positions and slots are rounded to this grid for the
                                 // assignment, so that GNSS noise cannot choose between
                                 // assignments that are equal within it (0 = exact), m
};

// What the master sends one UAV: its target (x, y, Δz).
struct UavTarget {
  int slot = 0;                  // index into the new formation's slots
  int sector = 0;                // direction sector (Algorithm 7.1); 0 without layers
  Vec3 target_m = Vec3::Zero();  // slot position; z = the UAV's own start altitude, m
  double dz_m = 0;  // altitude offset of Move_XY above the start altitude, m (0 without layers)
};

// The three stages of the mobility phase.
enum class Stage { kMoveZ, kMoveXY, kMoveZInitial };
// Number of stages.
inline constexpr int kStages = 3;
// Names of Stage: "move_z", "move_xy", "move_z_initial".
const EnumTable<Stage>& StageNames();

// Assigns start[i] (UAV i, its current GNSS position) a slot of `slots` (the
// new formation, absolute ENU; z ignored) and its layer. Throws
// std::invalid_argument if the counts differ, a value is not finite,
// sectors < 1 or sector_offset_m ≤ 0.
std::vector<UavTarget> PlanReconfiguration(std::span<const Vec3> start, std::span<const Vec3> slots,
                                           const ReconfigParams& params);

// Where UAV i is at the start and end of every stage: way[i][0] = start,
// way[i][1] = start + Δz, way[i][2] = slot + Δz, way[i][3] = slot at start altitude.
std::vector<std::array<Vec3, kStages + 1>> StageWaypoints(std::span<const Vec3> start,
                                                          std::span<const UavTarget> plan);

}  // namespace swarmsim::reconfig
