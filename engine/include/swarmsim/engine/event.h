// Typed events the engine emits, in deterministic order (time, then UAV index,
// then the order of the engine's phases within a tick).
#pragma once

#include <cstdint>
#include <string>

#include "swarmsim/core/vec.h"
#include "swarmsim/engine/command.h"
#include "swarmsim/engine/fault.h"
#include "swarmsim/engine/uav_index.h"

namespace swarmsim::engine {

// What happened.
enum class EventType : std::uint8_t {
  kCommandAccepted,   // command taken (command, command_id)
  kCommandRejected,   // command refused (reason, detail)
  kCommandCompleted,  // command's goal reached (take-off altitude, target, landed+disarmed, ...)
  kCommandAborted,    // superseded by another command or ended by a failure (detail)
  kCollision,         // new contact with other_uav or an obstacle (speed_m_s = normal impact speed)
  kCrash,             // contact faster than crash_speed_m_s; the UAV is failed
  kTouchdown,         // gentle ground/roof contact while landing (speed_m_s = descent speed)
  kDisarmed,          // motors stopped (command, auto-disarm after landing, or failure)
  kFault,             // an injected fault fired (fault)
  kBatteryDepleted,   // terminal voltage fell below the cut-off; motors stop
  kNearMiss,          // a pair came closer than near_miss_distance_m (other_uav)
};

// What a collision involved.
enum class ObstacleKind : std::uint8_t {
  kNone,      // not a collision
  kUav,       // another UAV (other_uav)
  kTerrain,   // ground plane or DEM
  kBuilding,  // a building (obstacle_index)
};

// One event.
struct Event {
  std::int64_t t_ns = 0;                        // sim time of the physics tick, ns
  EventType type = EventType::kFault;           // what happened
  UavIndex uav = 0;                             // the UAV concerned
  UavIndex other_uav = -1;                      // the other UAV, or -1
  ObstacleKind obstacle = ObstacleKind::kNone;  // collision partner kind
  std::int32_t obstacle_index = -1;             // building index, or -1
  std::uint64_t command_id = 0;                 // command events: the command's id
  CommandType command = CommandType::kHold;     // command events: its type
  RejectReason reason = RejectReason::kNone;    // kCommandRejected: why
  FaultType fault = FaultType::kMotorFailure;   // kFault: which
  double speed_m_s = 0.0;                       // impact / touchdown speed, m/s
  Vec3 position_m = Vec3::Zero();               // truth position at the event, ENU m
  std::string detail;                           // human-readable detail, may be empty
};

// Lower-case names of the event types ("collision", "touchdown", ...).
const EnumTable<EventType>& EventTypeNames();
// Lower-case names of the obstacle kinds ("none", "uav", "terrain", "building").
const EnumTable<ObstacleKind>& ObstacleKindNames();

}  // namespace swarmsim::engine
