// String names of the engine's enums (stable: they appear in logs and events.jsonl).
#include "swarmsim/engine/command.h"
#include "swarmsim/engine/event.h"
#include "swarmsim/engine/fault.h"
#include "swarmsim/engine/state.h"

namespace swarmsim::engine {

const char* CommandTypeName(CommandType type) {
  switch (type) {
    case CommandType::kArm:
      return "arm";
    case CommandType::kDisarm:
      return "disarm";
    case CommandType::kTakeoff:
      return "takeoff";
    case CommandType::kGoto:
      return "goto";
    case CommandType::kVelocity:
      return "velocity";
    case CommandType::kHold:
      return "hold";
    case CommandType::kLand:
      return "land";
  }
  return "unknown";
}

const char* RejectReasonName(RejectReason reason) {
  switch (reason) {
    case RejectReason::kNone:
      return "none";
    case RejectReason::kNotOwner:
      return "not_owner";
    case RejectReason::kNoSuchUav:
      return "no_such_uav";
    case RejectReason::kFailed:
      return "failed";
    case RejectReason::kNotArmed:
      return "not_armed";
    case RejectReason::kAlreadyArmed:
      return "already_armed";
    case RejectReason::kAirborne:
      return "airborne";
    case RejectReason::kNotAirborne:
      return "not_airborne";
    case RejectReason::kInvalidArgument:
      return "invalid_argument";
  }
  return "unknown";
}

const char* FaultTypeName(FaultType type) {
  switch (type) {
    case FaultType::kMotorFailure:
      return "motor_failure";
    case FaultType::kBatteryDrain:
      return "battery_drain";
    case FaultType::kGnssLoss:
      return "gnss_loss";
  }
  return "unknown";
}

const char* EventTypeName(EventType type) {
  switch (type) {
    case EventType::kCommandAccepted:
      return "command_accepted";
    case EventType::kCommandRejected:
      return "command_rejected";
    case EventType::kCommandCompleted:
      return "command_completed";
    case EventType::kCommandAborted:
      return "command_aborted";
    case EventType::kCollision:
      return "collision";
    case EventType::kCrash:
      return "crash";
    case EventType::kTouchdown:
      return "touchdown";
    case EventType::kDisarmed:
      return "disarmed";
    case EventType::kFault:
      return "fault";
    case EventType::kBatteryDepleted:
      return "battery_depleted";
    case EventType::kNearMiss:
      return "near_miss";
  }
  return "unknown";
}

const char* ObstacleKindName(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::kNone:
      return "none";
    case ObstacleKind::kUav:
      return "uav";
    case ObstacleKind::kTerrain:
      return "terrain";
    case ObstacleKind::kBuilding:
      return "building";
  }
  return "unknown";
}

const char* FlightModeName(FlightMode mode) {
  switch (mode) {
    case FlightMode::kDisarmed:
      return "disarmed";
    case FlightMode::kIdle:
      return "idle";
    case FlightMode::kTakeoff:
      return "takeoff";
    case FlightMode::kGoto:
      return "goto";
    case FlightMode::kVelocity:
      return "velocity";
    case FlightMode::kHold:
      return "hold";
    case FlightMode::kLand:
      return "land";
    case FlightMode::kFailed:
      return "failed";
  }
  return "unknown";
}

}  // namespace swarmsim::engine
