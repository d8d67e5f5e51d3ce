#include "swarmsim/cosim/outbox.h"

#include "swarmsim/interface/channels.h"

namespace swarmsim::cosim {

Outbox::Outbox(Transport& transport, std::string run_id, std::int32_t sender)
    : transport_(transport), prefix_(channels::Prefix(run_id)), sender_(sender) {}

void Outbox::BeginStep(std::int64_t step) {
  step_ = step;
  counts_.clear();
  history_.emplace_back(step, std::vector<Message>{});
  while (history_.size() > kHistorySteps) history_.pop_front();
}

std::int32_t Outbox::NextSeq(std::string_view channel) { return counts_[std::string(channel)]++; }

cosim_header_t Outbox::NextHeader(std::string_view channel, std::int64_t t_ns) {
  cosim_header_t header;
  header.t_ns = t_ns;
  header.sender = sender_;
  header.step = step_;
  header.seq = NextSeq(channel);
  return header;
}

void Outbox::Send(std::string channel, const cosim_header_t& header,
                  std::vector<std::uint8_t> bytes) {
  transport_.Publish(prefix_ + channel, bytes);
  history_.back().second.push_back(Message{std::move(channel), header, std::move(bytes)});
}

bool Outbox::Resend(std::int64_t step, const std::string& channel,
                    const std::vector<std::int32_t>& seqs) {
  for (const auto& [kept_step, messages] : history_) {
    if (kept_step != step) continue;
    for (const Message& m : messages) {
      if (m.channel != channel) continue;
      for (std::int32_t seq : seqs) {
        if (m.header.seq == seq) transport_.Publish(prefix_ + channel, m.bytes);
      }
    }
    return true;
  }
  return false;
}

}  // namespace swarmsim::cosim
