#include "swarmsim/muscop/muscop_messages.h"

#include "swarmsim/agent/bytes.h"

namespace swarmsim::muscop {

namespace {

constexpr std::size_t kSize = 1 + 4 + 2 + 4 + 12;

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
  agent::ByteWriter w(kSize);
  w.Put(static_cast<std::uint8_t>(m.type));
  w.Put(m.sender);
  w.Put(m.waypoint);
  w.Put(m.mission);
  for (int i = 0; i < 3; ++i) w.Put(m.position_m[i]);
  return w.Take();
}

std::optional<Message> Decode(std::span<const std::uint8_t> data) {
  agent::ByteReader r(data);
  std::uint8_t type = 0;
  if (!r.Get(&type) || type < 1 || type > kMessageTypes) return std::nullopt;
  Message m;
  m.type = static_cast<MessageType>(type);
  bool ok = r.Get(&m.sender) && r.Get(&m.waypoint) && r.Get(&m.mission);
  for (int i = 0; i < 3; ++i) ok = ok && r.Get(&m.position_m[i]);
  if (!ok || !r.AtEnd()) return std::nullopt;
  return m;
}

}  // namespace swarmsim::muscop
