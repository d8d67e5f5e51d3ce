// What a participant publishes in a step: fills every message's envelope,
// counts messages per channel for READY, and keeps recent steps to resend.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "swarmsim/cosim/message.h"
#include "swarmsim/cosim/transport.h"

namespace swarmsim::cosim {

/// Publication side of one participant.
class Outbox {
 public:
  /// `transport` must outlive the outbox; `sender` is this participant's id.
  Outbox(Transport& transport, std::string run_id, std::int32_t sender);

  /// Starts collecting the publications of `step`.
  void BeginStep(std::int64_t step);

  /// Publishes LCM data message `message` (a type whose first field is a cosim_header_t
  /// named `header`) on short channel `channel`, stamped with sim time `t_ns`.
  template <class T>
  void Publish(std::string_view channel, std::int64_t t_ns, T& message) {
    message.header = NextHeader(channel, t_ns);
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
    message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    Send(std::string(channel), message.header, std::move(bytes));
  }

  /// The envelope of the next message on short channel `channel`, stamped with sim time
  /// `t_ns` (takes the channel's next sequence number). For messages encoded elsewhere
  /// (the Python package): encode with this header, then PublishEncoded().
  cosim_header_t NextHeader(std::string_view channel, std::int64_t t_ns);

  /// Publishes `bytes`, an LCM data message encoded with `header` from NextHeader().
  void PublishEncoded(std::string_view channel, const cosim_header_t& header,
                      std::vector<std::uint8_t> bytes) {
    Send(std::string(channel), header, std::move(bytes));
  }

  /// Messages published on each channel during the current step.
  const std::map<std::string, std::int32_t>& counts() const { return counts_; }

  /// Publishes again the messages `seqs` of (`step`, `channel`). Returns false if that
  /// step is no longer kept.
  bool Resend(std::int64_t step, const std::string& channel, const std::vector<std::int32_t>& seqs);

  /// Steps kept for resending. Requests only ever name the publisher's current or
  /// previous step: STEP k+1 needs every READY k, and a READY k needs every message of
  /// step k-1; two more are margin. Each kept step holds that step's messages whole
  /// (netsim's RADIO_RX grows with the swarm squared under an all-hearing radio).
  static constexpr int kHistorySteps = 4;

 private:
  std::int32_t NextSeq(std::string_view channel);
  void Send(std::string channel, const cosim_header_t& header, std::vector<std::uint8_t> bytes);

  Transport& transport_;
  std::string prefix_;
  std::int32_t sender_;
  std::int64_t step_ = -1;
  std::map<std::string, std::int32_t> counts_;
  // History: per step, the messages in publication order.
  std::deque<std::pair<std::int64_t, std::vector<Message>>> history_;
};

}  // namespace swarmsim::cosim
