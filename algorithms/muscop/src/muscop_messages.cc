#include "swarmsim/muscop/muscop_messages.h"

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

const EnumTable<MessageType>& MessageTypeNames() {
  static const EnumTable<MessageType> table{{MessageType::kHello, "hello"},
                                            {MessageType::kData, "data"},
                                            {MessageType::kDataAck, "data_ack"},
                                            {MessageType::kReadyToFly, "ready_to_fly"},
                                            {MessageType::kReadyToFlyAck, "ready_to_fly_ack"},
                                            {MessageType::kReachWaypointAck, "reach_waypoint_ack"},
                                            {MessageType::kMoveToWaypoint, "move_to_waypoint"}};
  return table;
}

std::vector<std::uint8_t> Encode(const Message& m) {
  std::vector<std::uint8_t> out;
  out.reserve(kSize);
  Put(out, static_cast<std::uint8_t>(m.type));
  Put(out, m.sender);
  Put(out, m.waypoint);
  Put(out, m.mission);
  for (int i = 0; i < 3; ++i) Put(out, m.position_m[i]);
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
  for (int i = 0; i < 3; ++i) Get(data, pos, &m.position_m[i]);
  return m;
}

}  // namespace swarmsim::muscop
