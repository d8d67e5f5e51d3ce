// Large messages over a datagram bus: split into numbered pieces, paced, put
// back together by each receiver, with lost pieces asked for again.
//
// LCM splits a message into datagrams but has no flow control: a message larger
// than a receiver's UDP buffer loses datagrams every time it is sent, and so
// does any message sent again whole. This wrapper keeps every publish at most
// `chunk_bytes` and sends at most `window_bytes` at a time:
//
//   <channel>        a message of at most `threshold_bytes`, exactly as before
//   <channel>/CHUNK  cosim_chunk_t: one piece of a larger message
//   <channel>/NACK   cosim_chunk_request_t: a receiver asks for pieces it lacks
//
// The publisher sends a message's pieces in bursts of `window_bytes`, paced at
// `rate_bytes_per_s`, and keeps the message to answer requests. A receiver that
// has heard nothing of a message for `repair_after` asks for at most a window of
// the pieces it lacks (those before the last piece heard; the tail only after
// `tail_after` of silence, since the publisher may still be sending it). A
// message every piece of which is lost is asked for by the co-simulation's own
// RESEND: publishing the same bytes again on the same channel sends only its
// first piece, from which receivers learn what to ask for. A message is handed
// on once whole, so a partial message never reaches the handler.
//
// Memory is bounded: the publisher keeps its last `kept_bytes` of large
// messages, a receiver at most `partial_bytes` of incomplete ones (the oldest
// is dropped first) and drops one unheard of for `give_up_after`. Pieces carry
// their publisher's random id, so two publishers of one channel never mix;
// the run id in every channel name keeps runs apart.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "swarmsim/cosim/transport.h"

namespace swarmsim::cosim {

/// How ChunkedTransport splits and paces large messages.
struct ChunkingOptions {
  std::size_t threshold_bytes = 256 * 1024;       ///< larger messages are chunked [bytes]
  std::size_t chunk_bytes = 16 * 1024;            ///< bytes of message per piece
  std::size_t window_bytes = 256 * 1024;          ///< most bytes sent in one burst or one answer
  double rate_bytes_per_s = 256.0 * 1024 * 1024;  ///< pace of a first sending [bytes/s]
  std::chrono::microseconds repair_after{2'000};  ///< silence before asking for lost pieces
  std::chrono::microseconds tail_after{50'000};   ///< silence before asking for the tail
  std::chrono::seconds give_up_after{60};   ///< an incomplete message unheard this long is dropped
  std::size_t kept_bytes = 128u << 20;      ///< sent large messages kept for requests [bytes]
  std::size_t partial_bytes = 1024u << 20;  ///< incomplete messages kept at once [bytes]
};

/// Wraps another transport (owned) and chunks the messages larger than
/// `options.threshold_bytes`; smaller ones pass through untouched.
class ChunkedTransport final : public Transport {
 public:
  /// `inner` is owned. The publisher id on every piece is drawn from std::random_device.
  ChunkedTransport(std::unique_ptr<Transport> inner, ChunkingOptions options = {});
  ~ChunkedTransport() override;

  /// Dispatches as inner's Poll, and asks for lost pieces while a message is incomplete.
  /// Returns the number of whole messages handed on.
  int Poll(std::chrono::microseconds timeout) override;
  /// As Poll() while a message is incomplete; else inner's PollFor().
  int PollFor(std::chrono::microseconds timeout, int control_messages) override;
  /// Small messages: inner's Publish. Large ones: their pieces (blocks while pacing).
  void Publish(std::string_view channel, std::span<const std::uint8_t> data) override;
  /// Subscribes `channel` and its pieces.
  void Subscribe(const std::string& channel) override;
  void SetHandler(Handler handler) override { handler_ = std::move(handler); }

  /// Pieces sent again on request so far.
  std::int64_t pieces_resent() const { return pieces_resent_; }

 private:
  struct Sent;
  struct Partial;
  using Clock = std::chrono::steady_clock;
  using Key = std::pair<std::int64_t, std::int64_t>;  // origin, message

  void OnMessage(std::string_view channel, std::span<const std::uint8_t> data);
  void OnPiece(std::string_view channel, std::span<const std::uint8_t> data);
  void OnRequest(std::span<const std::uint8_t> data);
  void SendPieces(Sent& sent, const std::vector<std::int32_t>& indices, bool paced);
  void AskForMissing();
  void Forget(std::map<Key, Partial>::iterator it);

  std::unique_ptr<Transport> inner_;
  ChunkingOptions options_;
  Handler handler_;
  std::int64_t origin_;
  std::int64_t next_message_ = 0;
  std::deque<Sent> sent_;  // oldest first
  std::size_t sent_bytes_ = 0;
  std::set<std::string> request_channels_;  // <channel>/NACK subscribed
  std::map<Key, Partial> partials_;
  std::size_t partial_bytes_ = 0;
  std::deque<Key> done_;  // recently completed, so that late pieces start nothing
  int delivered_ = 0;
  std::int64_t pieces_resent_ = 0;
};

/// `inner` (an LCM bus, possibly behind a LossyTransport) wrapped in a ChunkedTransport
/// with default options, but chunking above `threshold_bytes` if that is not 0.
std::unique_ptr<Transport> WithChunking(std::unique_ptr<Transport> inner,
                                        std::size_t threshold_bytes);

}  // namespace swarmsim::cosim
