// The radio messages of the distributed take-off (little-endian, packed):
//   HELLO    type, sender, ground x/y/z                 discovery (every UAV)
//   PLAN     type, sender, chunk, chunks, release, steps, n, n x {uav, rank, step, slot x/y/z}
//   PLAN_ACK type, sender                                a UAV holds the whole plan
//   GO       type, sender, released step                 steps <= released may fly
//   AT_SA1   type, sender                                fast-sequential release
//   IN_SLOT  type, sender                                the UAV holds its slot
//   DONE     type, sender                                every UAV is in its slot
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "swarmsim/core/vec.h"

namespace swarmsim::takeoff {

/// Message types.
enum class MessageType : std::uint8_t { kHello = 1, kPlan, kPlanAck, kGo, kAtSa1, kInSlot, kDone };

/// What one UAV is told by the plan.
struct PlanEntry {
  std::int32_t uav = 0;    ///< UAV id
  std::uint16_t rank = 0;  ///< place in the master-candidate order (0 = master)
  std::uint16_t step = 0;  ///< take-off step it belongs to
  swarmsim::Vec3 slot_m = swarmsim::Vec3::Zero();  ///< absolute slot position, ENU [m]
};

/// One decoded message (fields beyond `type` and `sender` as the type needs).
struct Message {
  MessageType type = MessageType::kHello;            ///< which message
  std::int32_t sender = 0;                           ///< sending UAV id
  swarmsim::Vec3 ground_m = swarmsim::Vec3::Zero();  ///< HELLO: announced ground position [m]
  std::uint16_t chunk = 0;                           ///< PLAN: chunk index
  std::uint16_t chunks = 0;                          ///< PLAN: chunk count
  std::uint8_t release = 0;        ///< PLAN: 0 = when the previous step is in its slots, 1 = at SA1
  std::uint16_t steps = 0;         ///< PLAN: number of steps
  std::vector<PlanEntry> entries;  ///< PLAN: entries of this chunk
  std::uint16_t released_step = 0;  ///< GO: highest step allowed to fly
};

/// Plan entries per PLAN message (fits the 1472-byte maximum payload).
inline constexpr int kEntriesPerChunk = 40;

/// Encodes `message` for the radio.
std::vector<std::uint8_t> Encode(const Message& message);

/// Decodes a payload; nullopt if it is not a well-formed take-off message.
std::optional<Message> Decode(std::span<const std::uint8_t> data);

}  // namespace swarmsim::takeoff
