#include "swarmsim/reconfig/reconfig_messages.h"

#include "swarmsim/agent/bytes.h"

namespace swarmsim::reconfig {
namespace {

constexpr std::uint8_t kMagic = 0x52;

}  // namespace

const EnumTable<MessageType>& MessageTypeNames() {
  static const EnumTable<MessageType> table{{MessageType::kReady, "ready"},
                                            {MessageType::kTarget, "target"},
                                            {MessageType::kTargetAck, "target_ack"},
                                            {MessageType::kStage, "stage"},
                                            {MessageType::kStageAck, "stage_ack"}};
  return table;
}

std::vector<std::uint8_t> Encode(const Message& m) {
  agent::ByteWriter w;
  w.Put(kMagic);
  w.Put(static_cast<std::uint8_t>(m.type));
  w.Put(m.sender);
  switch (m.type) {
    case MessageType::kReady:
      for (double v : m.position_m) w.Put(v);
      break;
    case MessageType::kTarget:
      w.Put(m.uav);
      for (double v : m.target_m) w.Put(v);
      w.Put(m.dz_m);
      for (double v : m.slot_offset_m) w.Put(v);
      w.Put(static_cast<std::uint16_t>(m.candidates.size()));
      for (std::int32_t c : m.candidates) w.Put(c);
      break;
    case MessageType::kTargetAck:
      break;
    case MessageType::kStage:
    case MessageType::kStageAck:
      w.Put(m.stage);
      if (m.type == MessageType::kStage) w.Put(m.leave_ns);
      break;
  }
  return w.Take();
}

std::optional<Message> Decode(std::span<const std::uint8_t> data) {
  agent::ByteReader r(data);
  std::uint8_t magic = 0, type = 0;
  if (!r.Get(&magic) || magic != kMagic || !r.Get(&type) || type < 1 || type > kMessageTypes)
    return std::nullopt;
  Message m;
  m.type = static_cast<MessageType>(type);
  bool ok = r.Get(&m.sender);
  switch (m.type) {
    case MessageType::kReady:
      for (double& v : m.position_m) ok = ok && r.Get(&v);
      break;
    case MessageType::kTarget: {
      ok = ok && r.Get(&m.uav);
      for (double& v : m.target_m) ok = ok && r.Get(&v);
      ok = ok && r.Get(&m.dz_m);
      for (double& v : m.slot_offset_m) ok = ok && r.Get(&v);
      std::uint16_t n = 0;
      ok = ok && r.Get(&n);
      for (std::uint16_t i = 0; ok && i < n; ++i) {
        std::int32_t c = 0;
        ok = r.Get(&c);
        m.candidates.push_back(c);
      }
      break;
    }
    case MessageType::kTargetAck:
      break;
    case MessageType::kStage:
    case MessageType::kStageAck:
      ok = ok && r.Get(&m.stage) && (m.type != MessageType::kStage || r.Get(&m.leave_ns));
      ok = ok && m.stage >= 1 && m.stage <= kStageDone;
      break;
  }
  if (!ok || !r.AtEnd()) return std::nullopt;
  return m;
}

}  // namespace swarmsim::reconfig
