#include "swarmsim/takeoff/takeoff_messages.h"

#include "swarmsim/agent/bytes.h"

namespace swarmsim::takeoff {

std::vector<std::uint8_t> Encode(const Message& m) {
  agent::ByteWriter w;
  w.Put(static_cast<std::uint8_t>(m.type));
  w.Put(m.sender);
  switch (m.type) {
    case MessageType::kHello:
      for (int i = 0; i < 3; ++i) w.Put(m.ground_m[i]);
      break;
    case MessageType::kPlan:
      w.Put(m.chunk);
      w.Put(m.chunks);
      w.Put(m.release);
      w.Put(m.steps);
      w.Put(static_cast<std::uint16_t>(m.entries.size()));
      for (const PlanEntry& e : m.entries) {
        w.Put(e.uav);
        w.Put(e.rank);
        w.Put(e.step);
        for (int k = 0; k < 3; ++k) w.Put(e.slot_m[k]);
      }
      break;
    case MessageType::kGo:
      w.Put(m.released_step);
      break;
    default:
      break;
  }
  return w.Take();
}

std::optional<Message> Decode(std::span<const std::uint8_t> data) {
  agent::ByteReader r(data);
  Message m;
  std::uint8_t type = 0;
  if (!r.Get(&type) || type < 1 || type > 7 || !r.Get(&m.sender)) return std::nullopt;
  m.type = static_cast<MessageType>(type);
  bool ok = true;
  switch (m.type) {
    case MessageType::kHello:
      for (int i = 0; i < 3; ++i) ok = ok && r.Get(&m.ground_m[i]);
      break;
    case MessageType::kPlan: {
      std::uint16_t n = 0;
      ok = r.Get(&m.chunk) && r.Get(&m.chunks) && r.Get(&m.release) && r.Get(&m.steps) && r.Get(&n);
      for (std::uint16_t i = 0; ok && i < n; ++i) {
        PlanEntry e;
        ok = r.Get(&e.uav) && r.Get(&e.rank) && r.Get(&e.step);
        for (int k = 0; k < 3; ++k) ok = ok && r.Get(&e.slot_m[k]);
        m.entries.push_back(e);
      }
      break;
    }
    case MessageType::kGo:
      ok = r.Get(&m.released_step);
      break;
    default:
      break;
  }
  if (!ok || !r.AtEnd()) return std::nullopt;
  return m;
}

}  // namespace swarmsim::takeoff
