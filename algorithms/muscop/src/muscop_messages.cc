#include "muscop_messages.h"

#include <cstring>

namespace swarmsim::muscop {

namespace {

constexpr std::size_t kSize = 1 + 4 + 2 + 4 + 12;

template <class T>
void Put(std::vector<std::uint8_t>& out, T value) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
  out.insert(out.end(), p, p + sizeof value);
}

template <class T>
void Get(std::span<const std::uint8_t> in, std::size_t& pos, T* value) {
  std::memcpy(value, in.data() + pos, sizeof(T));
  pos += sizeof(T);
}

}  // namespace

std::string_view MessageName(MessageType type) {
  switch (type) {
    case MessageType::kHello: return "hello";
    case MessageType::kData: return "data";
    case MessageType::kDataAck: return "data_ack";
    case MessageType::kReadyToFly: return "ready_to_fly";
    case MessageType::kReadyToFlyAck: return "ready_to_fly_ack";
    case MessageType::kReachWaypointAck: return "reach_waypoint_ack";
    case MessageType::kMoveToWaypoint: return "move_to_waypoint";
  }
  return "unknown";
}

std::vector<std::uint8_t> Encode(const Message& m) {
  std::vector<std::uint8_t> out;
  out.reserve(kSize);
  Put(out, static_cast<std::uint8_t>(m.type));
  Put(out, m.sender);
  Put(out, m.waypoint);
  Put(out, m.mission);
  for (float v : m.position_m) Put(out, v);
  return out;
}

std::optional<Message> Decode(std::span<const std::uint8_t> data) {
  if (data.size() != kSize) return std::nullopt;
  std::size_t pos = 0;
  std::uint8_t type = 0;
  Get(data, pos, &type);
  if (type < 1 || type > kMessageTypes) return std::nullopt;
  Message m;
  m.type = static_cast<MessageType>(type);
  Get(data, pos, &m.sender);
  Get(data, pos, &m.waypoint);
  Get(data, pos, &m.mission);
  for (float& v : m.position_m) Get(data, pos, &v);
  return m;
}

}  // namespace swarmsim::muscop
