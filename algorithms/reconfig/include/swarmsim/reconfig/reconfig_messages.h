// The radio messages of the mid-air reconfiguration (thesis §7.1.1), one
// little-endian layout with a header every module's decoder can tell apart
// (magic 0x52 'R' first; MUSCOP's and the take-off's first byte is a small
// type number):
//   magic u8, type u8, sender i32, then by type
//   Ready       position f64 x3                           (slave: in the module, here I am)
//   Target      uav i32, target x, y f64, dz f64, slot offset x, y f64,
//               candidates u16 + i32 each                 (master -> one UAV, phase 1)
//   TargetAck   -                                         (slave: target received)
//   Stage       stage u8 (1 Move_Z, 2 Move_XY, 3 Move_Z_Initial, 4 done), leave_ns i64  (master)
//   StageAck    stage u8                                  (slave: that stage's move finished)
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/time.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::reconfig {

/// Message types.
enum class MessageType : std::uint8_t { kReady = 1, kTarget, kTargetAck, kStage, kStageAck };

/// Number of message types (their values are 1..kMessageTypes).
inline constexpr int kMessageTypes = 5;

/// Stage number of the Stage message that ends the reconfiguration.
inline constexpr std::uint8_t kStageDone = 4;

/// Names of MessageType: "ready", "target", "target_ack", "stage", "stage_ack" (the
/// metrics' keys).
const EnumTable<MessageType>& MessageTypeNames();

/// One decoded message; fields not carried by its type keep their defaults.
struct Message {
  MessageType type = MessageType::kReady;              ///< which message
  std::int32_t sender = 0;                             ///< sending UAV id
  swarmsim::Vec3 position_m = swarmsim::Vec3::Zero();  ///< Ready: sender's GNSS estimate, ENU [m]
  std::int32_t uav = -1;                               ///< Target: the UAV the target is for
  swarmsim::Vec2 target_m = swarmsim::Vec2::Zero();    ///< Target: slot position, ENU x, y [m]
  double dz_m = 0;  ///< Target: Move_XY altitude above the start altitude [m]
  swarmsim::Vec2 slot_offset_m =
      swarmsim::Vec2::Zero();  ///< Target: slot offset from the new formation centre [m]
  std::vector<std::int32_t>
      candidates;          ///< Target: master candidates of the new formation, in order
  std::uint8_t stage = 0;  ///< Stage, StageAck: 1..3 the stages, 4 done
  TimeNs leave_ns = 0;     ///< Stage 4: when every UAV leaves the module together [ns]
};

/// Encodes `message` for the radio.
std::vector<std::uint8_t> Encode(const Message& message);

/// Decodes a payload; nullopt if it is not a well-formed reconfiguration message.
std::optional<Message> Decode(std::span<const std::uint8_t> data);

}  // namespace swarmsim::reconfig
