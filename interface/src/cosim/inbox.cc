#include "swarmsim/cosim/inbox.h"

#include <algorithm>

namespace swarmsim::cosim {

bool DecodeHeader(const std::uint8_t* data, std::size_t size, cosim_header_t* header) {
  constexpr int kFingerprintBytes = 8;
  if (size < kFingerprintBytes) return false;
  // _decodeNoHash reads the nested struct exactly as LCM lays it out inside the parent.
  return header->_decodeNoHash(data, kFingerprintBytes, static_cast<int>(size)) > 0;
}

const std::vector<Message>& Inputs::On(const std::string& channel) const {
  static const std::vector<Message> kNone;
  auto it = by_channel_.find(channel);
  return it == by_channel_.end() ? kNone : it->second;
}

bool Inbox::Add(Message message) {
  if (!Watches(message.channel) || message.header.sender == self_) return false;
  if (message.header.step < oldest_wanted_) return false;
  Key key{message.header.sender, message.channel, message.header.seq};
  auto& step = by_step_[message.header.step];
  return step.try_emplace(std::move(key), std::move(message)).second;
}

std::vector<Missing> Inbox::MissingFor(std::int64_t step, const Manifest& manifest) const {
  std::vector<Missing> result;
  auto it = by_step_.find(step);
  for (const cosim_count_t& entry : manifest) {
    if (entry.sender == self_ || !Watches(entry.channel)) continue;
    Missing missing{entry.sender, entry.channel, {}};
    for (std::int32_t seq = 0; seq < entry.count; ++seq) {
      bool have = it != by_step_.end() &&
                  it->second.count(Key{entry.sender, entry.channel, seq}) > 0;
      if (!have) missing.seqs.push_back(seq);
    }
    if (!missing.seqs.empty()) result.push_back(std::move(missing));
  }
  return result;
}

Inputs Inbox::Take(std::int64_t step) {
  Inputs inputs;
  auto it = by_step_.find(step);
  if (it != by_step_.end()) {
    for (auto& [key, message] : it->second) {
      inputs.by_channel_[message.channel].push_back(std::move(message));
    }
  }
  for (auto& [channel, messages] : inputs.by_channel_) {
    std::sort(messages.begin(), messages.end(), InputOrder);
  }
  by_step_.erase(by_step_.begin(), by_step_.upper_bound(step));
  oldest_wanted_ = step + 1;
  return inputs;
}

}  // namespace swarmsim::cosim
