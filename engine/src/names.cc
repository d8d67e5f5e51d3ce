// String names of the engine's enums (stable: they appear in logs and events.jsonl).
#include "swarmsim/core/enum_table.h"
#include "swarmsim/engine/command.h"
#include "swarmsim/engine/event.h"
#include "swarmsim/engine/fault.h"
#include "swarmsim/engine/state.h"

namespace swarmsim::engine {

const char* CommandTypeName(CommandType type) {
  static const EnumTable<CommandType> names{
      {CommandType::kArm, "arm"},           {CommandType::kDisarm, "disarm"},
      {CommandType::kTakeoff, "takeoff"},   {CommandType::kGoto, "goto"},
      {CommandType::kVelocity, "velocity"}, {CommandType::kHold, "hold"},
      {CommandType::kLand, "land"},
  };
  return names.Name(type).c_str();
}

const char* RejectReasonName(RejectReason reason) {
  static const EnumTable<RejectReason> names{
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
  return names.Name(reason).c_str();
}

const char* FaultTypeName(FaultType type) {
  static const EnumTable<FaultType> names{
      {FaultType::kMotorFailure, "motor_failure"},
      {FaultType::kBatteryDrain, "battery_drain"},
      {FaultType::kGnssLoss, "gnss_loss"},
  };
  return names.Name(type).c_str();
}

const char* EventTypeName(EventType type) {
  static const EnumTable<EventType> names{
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
  return names.Name(type).c_str();
}

const char* ObstacleKindName(ObstacleKind kind) {
  static const EnumTable<ObstacleKind> names{
      {ObstacleKind::kNone, "none"},
      {ObstacleKind::kUav, "uav"},
      {ObstacleKind::kTerrain, "terrain"},
      {ObstacleKind::kBuilding, "building"},
  };
  return names.Name(kind).c_str();
}

const char* FlightModeName(FlightMode mode) {
  static const EnumTable<FlightMode> names{
      {FlightMode::kDisarmed, "disarmed"}, {FlightMode::kIdle, "idle"},
      {FlightMode::kTakeoff, "takeoff"},   {FlightMode::kGoto, "goto"},
      {FlightMode::kVelocity, "velocity"}, {FlightMode::kHold, "hold"},
      {FlightMode::kLand, "land"},         {FlightMode::kFailed, "failed"},
  };
  return names.Name(mode).c_str();
}

}  // namespace swarmsim::engine
