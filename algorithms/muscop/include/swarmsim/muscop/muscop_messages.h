// The radio messages of MUSCOP (thesis §6.1), one fixed little-endian layout
// for all (23 bytes):
//   type u8, sender i32, waypoint i16, mission u32, position f32 x3
// `waypoint` is the waypoint the message is about (ReachWaypointAck: the last
// reached; MoveToWaypoint: the one to fly to, = waypoint count for "land"),
// `mission` the fingerprint of the sender's mission (Data, DataAck), `position`
// the sender's GNSS estimate (Hello: its ground position; others: now).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/vec.h"

namespace swarmsim::muscop {

/// Message types; kHello is swarmsim's discovery for `start: ground` (the thesis does it in ch. 4).
enum class MessageType : std::uint8_t {
  kHello = 1,
  kData,
  kDataAck,
  kReadyToFly,
  kReadyToFlyAck,
  kReachWaypointAck,
  kMoveToWaypoint,
};

/// Number of message types (their values are 1..kMessageTypes).
inline constexpr int kMessageTypes = 7;

/// Names of MessageType: "hello", "data", ..., "move_to_waypoint" (the metrics' keys).
const EnumTable<MessageType>& MessageTypeNames();

/// One decoded message.
struct Message {
  MessageType type = MessageType::kHello;  ///< which message
  std::int32_t sender = 0;                 ///< sending UAV id
  std::int16_t waypoint = -1;              ///< waypoint index the message is about (-1 = none)
  std::uint32_t mission = 0;               ///< sender's mission fingerprint
  Eigen::Vector3f position_m = Eigen::Vector3f::Zero();  ///< sender's position estimate, ENU [m]
};

/// Encodes `message` for the radio.
std::vector<std::uint8_t> Encode(const Message& message);

/// Decodes a payload; nullopt if it is not a well-formed MUSCOP message.
std::optional<Message> Decode(std::span<const std::uint8_t> data);

}  // namespace swarmsim::muscop
