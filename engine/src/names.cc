// String names of the engine's enums (stable: they appear in logs and events.jsonl).
#include "swarmsim/core/enum_table.h"
#include "swarmsim/engine/command.h"
#include "swarmsim/engine/event.h"
#include "swarmsim/engine/fault.h"
#include "swarmsim/engine/state.h"

namespace swarmsim::engine {

const EnumTable<CommandType>& CommandTypeNames() {
  static const EnumTable<CommandType> table{
      {CommandType::kArm, "arm"},           {CommandType::kDisarm, "disarm"},
      {CommandType::kTakeoff, "takeoff"},   {CommandType::kGoto, "goto"},
      {CommandType::kVelocity, "velocity"}, {CommandType::kHold, "hold"},
      {CommandType::kLand, "land"},
  };
  return table;
}

const EnumTable<RejectReason>& RejectReasonNames() {
  static const EnumTable<RejectReason> table{
      {RejectReason::kNone, "none"},
      {RejectReason::kNotOwner, "not_owner"},
      {RejectReason::kNoSuchUav, "no_such_uav"},
      {RejectReason::kFailed, "failed"},
      {RejectReason::kNotArmed, "not_armed"},
      {RejectReason::kAlreadyArmed, "already_armed"},
      {RejectReason::kAirborne, "airborne"},
      {RejectReason::kNotAirborne, "not_airborne"},
      {RejectReason::kInvalidArgument, "invalid_argument"},
  };
  return table;
}

const EnumTable<FaultType>& FaultTypeNames() {
  static const EnumTable<FaultType> table{
      {FaultType::kMotorFailure, "motor_failure"},
      {FaultType::kBatteryDrain, "battery_drain"},
      {FaultType::kGnssLoss, "gnss_loss"},
  };
  return table;
}

const EnumTable<EventType>& EventTypeNames() {
  static const EnumTable<EventType> table{
      {EventType::kCommandAccepted, "command_accepted"},
      {EventType::kCommandRejected, "command_rejected"},
      {EventType::kCommandCompleted, "command_completed"},
      {EventType::kCommandAborted, "command_aborted"},
      {EventType::kCollision, "collision"},
      {EventType::kCrash, "crash"},
      {EventType::kTouchdown, "touchdown"},
      {EventType::kDisarmed, "disarmed"},
      {EventType::kFault, "fault"},
      {EventType::kBatteryDepleted, "battery_depleted"},
      {EventType::kNearMiss, "near_miss"},
  };
  return table;
}

const EnumTable<ObstacleKind>& ObstacleKindNames() {
  static const EnumTable<ObstacleKind> table{
      {ObstacleKind::kNone, "none"},
      {ObstacleKind::kUav, "uav"},
      {ObstacleKind::kTerrain, "terrain"},
      {ObstacleKind::kBuilding, "building"},
  };
  return table;
}

const EnumTable<FlightMode>& FlightModeNames() {
  static const EnumTable<FlightMode> table{
      {FlightMode::kDisarmed, "disarmed"}, {FlightMode::kIdle, "idle"},
      {FlightMode::kTakeoff, "takeoff"},   {FlightMode::kGoto, "goto"},
      {FlightMode::kVelocity, "velocity"}, {FlightMode::kHold, "hold"},
      {FlightMode::kLand, "land"},         {FlightMode::kFailed, "failed"},
  };
  return table;
}

}  // namespace swarmsim::engine
