#include "swarmsim/reconfig/reconfig_messages.h"

#include <cstring>

namespace swarmsim::reconfig {
namespace {

constexpr std::uint8_t kMagic = 0x52;
constexpr std::size_t kHeader = 1 + 1 + 4;
constexpr std::size_t kTargetFixed = 4 + 5 * 8 + 2;

template <typename T>
void Put(std::vector<std::uint8_t>& out, T value) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
  out.insert(out.end(), p, p + sizeof value);
}

template <typename T>
T Get(std::span<const std::uint8_t> in, std::size_t& pos) {
  T value;
  std::memcpy(&value, in.data() + pos, sizeof(T));
  pos += sizeof(T);
  return value;
}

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
  std::vector<std::uint8_t> out;
  Put(out, kMagic);
  Put(out, static_cast<std::uint8_t>(m.type));
  Put(out, m.sender);
  switch (m.type) {
    case MessageType::kReady:
      for (double v : m.position_m) Put(out, v);
      break;
    case MessageType::kTarget:
      Put(out, m.uav);
      for (double v : m.target_m) Put(out, v);
      Put(out, m.dz_m);
      for (double v : m.slot_offset_m) Put(out, v);
      Put(out, static_cast<std::uint16_t>(m.candidates.size()));
      for (std::int32_t c : m.candidates) Put(out, c);
      break;
    case MessageType::kTargetAck:
      break;
    case MessageType::kStage:
      Put(out, m.stage);
      Put(out, m.leave_ns);
      break;
    case MessageType::kStageAck:
      Put(out, m.stage);
      break;
  }
  return out;
}

std::optional<Message> Decode(std::span<const std::uint8_t> data) {
  if (data.size() < kHeader || data[0] != kMagic) return std::nullopt;
  const std::uint8_t type = data[1];
  if (type < 1 || type > kMessageTypes) return std::nullopt;
  Message m;
  m.type = static_cast<MessageType>(type);
  std::size_t pos = 2;
  m.sender = Get<std::int32_t>(data, pos);
  const std::size_t body = data.size() - kHeader;
  switch (m.type) {
    case MessageType::kReady:
      if (body != 3 * 8) return std::nullopt;
      for (double& v : m.position_m) v = Get<double>(data, pos);
      break;
    case MessageType::kTarget: {
      if (body < kTargetFixed) return std::nullopt;
      m.uav = Get<std::int32_t>(data, pos);
      for (double& v : m.target_m) v = Get<double>(data, pos);
      m.dz_m = Get<double>(data, pos);
      for (double& v : m.slot_offset_m) v = Get<double>(data, pos);
      const auto n = Get<std::uint16_t>(data, pos);
      if (body != kTargetFixed + 4u * n) return std::nullopt;
      for (std::uint16_t i = 0; i < n; ++i) m.candidates.push_back(Get<std::int32_t>(data, pos));
      break;
    }
    case MessageType::kTargetAck:
      if (body != 0) return std::nullopt;
      break;
    case MessageType::kStage:
    case MessageType::kStageAck:
      if (body != (m.type == MessageType::kStage ? 1u + 8u : 1u)) return std::nullopt;
      m.stage = Get<std::uint8_t>(data, pos);
      if (m.type == MessageType::kStage) m.leave_ns = Get<std::int64_t>(data, pos);
      if (m.stage < 1 || m.stage > kStageDone) return std::nullopt;
      break;
  }
  return m;
}

}  // namespace swarmsim::reconfig
