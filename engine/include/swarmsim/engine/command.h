// Commands an owning module sends to one UAV, and the engine's answer.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::engine {

// What a command asks for.
enum class CommandType : std::uint8_t {
  kArm,       // spin motors at idle; only on the ground, disarmed, healthy
  kDisarm,    // stop motors; only on the ground
  kTakeoff,   // climb vertically to altitude_m above the ground under the UAV
  kGoto,      // fly straight to target_m at speed_m_s, stop at the target
  kVelocity,  // track velocity_m_s (ENU) until another command
  kHold,      // brake and hold the stopping point
  kLand,      // descend (slow below land_final_altitude_m), touchdown, auto-disarm
};

// One command. Unused fields are ignored for the given type.
struct Command {
  CommandType type = CommandType::kHold;  // what to do
  std::uint64_t id = 0;                   // caller's id, echoed in events
  double altitude_m = 0.0;                // kTakeoff: height above ground, > 0
  Vec3 target_m = Vec3::Zero();           // kGoto: ENU target position, m
  double speed_m_s = 0.0;                 // kGoto: cruise speed, 0 < s <= limit
  Vec3 velocity_m_s = Vec3::Zero();       // kVelocity: ENU velocity set-point
  double yaw_rad =
      std::numeric_limits<double>::quiet_NaN();  // heading (ENU, from +x CCW); NaN = keep
};

// Why a command was rejected.
enum class RejectReason : std::uint8_t {
  kNone,             // accepted
  kNotOwner,         // module does not own the UAV (counted)
  kNoSuchUav,        // index out of range
  kFailed,           // UAV has crashed or failed
  kNotArmed,         // needs armed motors
  kAlreadyArmed,     // arm while armed
  kAirborne,         // arm/disarm/takeoff while flying
  kNotAirborne,      // goto/velocity/hold/land on the ground
  kInvalidArgument,  // a value out of its allowed range
};

// The immediate answer of ApplyCommand.
struct CommandResult {
  bool accepted = false;                      // true if the command was taken
  RejectReason reason = RejectReason::kNone;  // why not, if rejected
  std::string message;                        // human-readable reason, empty if accepted
};

// Short lower-case names of the command types, for logs ("arm", "goto", ...).
const EnumTable<CommandType>& CommandTypeNames();
// Short lower-case names of the reject reasons ("none", "not_owner", ...).
const EnumTable<RejectReason>& RejectReasonNames();

}  // namespace swarmsim::engine
