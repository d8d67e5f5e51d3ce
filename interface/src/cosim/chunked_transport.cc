#include "swarmsim/cosim/chunked_transport.h"

#include <algorithm>
#include <cstring>
#include <random>
#include <regex>
#include <thread>

#include "resend.h"
#include "swarmsim/cosim/message.h"
#include "swarmsim/cosim_chunk_request_t.hpp"
#include "swarmsim/cosim_chunk_t.hpp"

namespace swarmsim::cosim {

namespace {

constexpr std::string_view kPieceSuffix = "/CHUNK";
constexpr std::string_view kRequestSuffix = "/NACK";
constexpr std::size_t kDoneKept = 1024;  // completed messages remembered

std::int64_t RandomOrigin() {
  std::random_device device;
  return static_cast<std::int64_t>((std::uint64_t{device()} << 32) ^ device());
}

}  // namespace

/// A large message this transport published, kept to answer requests.
struct ChunkedTransport::Sent {
  std::string channel;                  // full channel name
  std::int64_t message;                 // number at this origin
  std::vector<std::uint8_t> bytes;      // the whole message
  std::int32_t n_chunks;                // pieces
  std::vector<Clock::time_point> sent;  // when each piece last went out
};

/// A large message being put back together.
struct ChunkedTransport::Partial {
  std::string channel;              // full channel name
  std::vector<std::uint8_t> bytes;  // the whole message, filled as pieces arrive
  std::vector<bool> have;           // per piece
  std::int32_t missing;             // pieces not yet here
  std::int32_t highest = -1;        // highest piece number heard
  bool asked_tail = false;          // asked for pieces past `highest` (the first send is over)
  Clock::time_point last_heard;     // last new piece
  Clock::time_point last_asked;     // last request
  Clock::duration ask_every;        // between requests; doubles while nothing comes
};

ChunkedTransport::ChunkedTransport(std::unique_ptr<Transport> inner, ChunkingOptions options)
    : inner_(std::move(inner)), options_(options), origin_(RandomOrigin()) {
  inner_->SetHandler([this](std::string_view channel, std::span<const std::uint8_t> data) {
    OnMessage(channel, data);
  });
}

ChunkedTransport::~ChunkedTransport() = default;

void ChunkedTransport::Subscribe(const std::string& channel) {
  inner_->Subscribe(channel);
  // A pattern such as "SWARMSIM/<run>/.*" already takes the pieces.
  const std::string pieces = channel + std::string(kPieceSuffix);
  bool covered = false;
  try {
    covered = std::regex_match(pieces, std::regex(channel));
  } catch (const std::regex_error&) {  // a pattern only LCM's POSIX syntax takes
  }
  if (!covered) inner_->Subscribe(pieces);
}

void ChunkedTransport::Publish(std::string_view channel, std::span<const std::uint8_t> data) {
  if (data.size() <= options_.threshold_bytes) {
    inner_->Publish(channel, data);
    return;
  }
  const std::string name(channel);
  if (request_channels_.insert(name).second) inner_->Subscribe(name + std::string(kRequestSuffix));
  for (auto it = sent_.rbegin(); it != sent_.rend(); ++it) {
    if (it->channel == name && it->bytes.size() == data.size() &&
        std::memcmp(it->bytes.data(), data.data(), data.size()) == 0) {
      // Sent again (a RESEND): its first piece tells a receiver that has nothing what to ask for.
      SendPieces(*it, {0}, false);
      return;
    }
  }
  const auto n_chunks =
      static_cast<std::int32_t>((data.size() + options_.chunk_bytes - 1) / options_.chunk_bytes);
  sent_.push_back(Sent{name, next_message_++, std::vector<std::uint8_t>(data.begin(), data.end()),
                       n_chunks,
                       std::vector<Clock::time_point>(static_cast<std::size_t>(n_chunks))});
  sent_bytes_ += data.size();
  while (sent_.size() > 1 && sent_bytes_ > options_.kept_bytes) {
    sent_bytes_ -= sent_.front().bytes.size();
    sent_.pop_front();
  }
  std::vector<std::int32_t> all(static_cast<std::size_t>(n_chunks));
  for (std::int32_t i = 0; i < n_chunks; ++i) all[static_cast<std::size_t>(i)] = i;
  SendPieces(sent_.back(), all, true);
}

void ChunkedTransport::SendPieces(Sent& sent, const std::vector<std::int32_t>& indices,
                                  bool paced) {
  const std::string channel = sent.channel + std::string(kPieceSuffix);
  const auto burst = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
      static_cast<double>(options_.window_bytes) / options_.rate_bytes_per_s));
  auto burst_end = Clock::now() + burst;
  std::size_t in_burst = 0;
  cosim_chunk_t piece;
  piece.origin = origin_;
  piece.message = sent.message;
  piece.total_bytes = static_cast<std::int64_t>(sent.bytes.size());
  piece.n_chunks = sent.n_chunks;
  for (std::int32_t index : indices) {
    const std::size_t offset = static_cast<std::size_t>(index) * options_.chunk_bytes;
    const std::size_t size = std::min(options_.chunk_bytes, sent.bytes.size() - offset);
    piece.index = index;
    piece.offset = static_cast<std::int64_t>(offset);
    piece.n_bytes = static_cast<std::int32_t>(size);
    piece.data.assign(sent.bytes.begin() + static_cast<std::ptrdiff_t>(offset),
                      sent.bytes.begin() + static_cast<std::ptrdiff_t>(offset + size));
    inner_->Publish(channel, Encode(piece));
    sent.sent[static_cast<std::size_t>(index)] = Clock::now();
    in_burst += size;
    if (paced && in_burst >= options_.window_bytes) {
      std::this_thread::sleep_until(burst_end);
      burst_end += burst;
      in_burst = 0;
    }
  }
}

void ChunkedTransport::OnMessage(std::string_view channel, std::span<const std::uint8_t> data) {
  if (channel.ends_with(kPieceSuffix)) {
    OnPiece(channel.substr(0, channel.size() - kPieceSuffix.size()), data);
  } else if (channel.ends_with(kRequestSuffix)) {
    OnRequest(data);
  } else if (handler_) {
    ++delivered_;
    handler_(channel, data);
  }
}

void ChunkedTransport::OnPiece(std::string_view channel, std::span<const std::uint8_t> data) {
  cosim_chunk_t piece;
  if (!DecodeAs(data, &piece)) return;
  if (piece.n_chunks < 1 || piece.index < 0 || piece.index >= piece.n_chunks || piece.offset < 0 ||
      piece.n_bytes < 0 || piece.total_bytes < 1 ||
      piece.offset + piece.n_bytes > piece.total_bytes ||
      static_cast<std::size_t>(piece.total_bytes) > options_.partial_bytes) {
    return;
  }
  const Key key{piece.origin, piece.message};
  if (piece.origin == origin_ || std::find(done_.begin(), done_.end(), key) != done_.end()) return;
  const auto total = static_cast<std::size_t>(piece.total_bytes);
  const auto now = Clock::now();
  auto it = partials_.find(key);
  if (it == partials_.end()) {
    while (!partials_.empty() && partial_bytes_ + total > options_.partial_bytes) {
      Forget(std::min_element(partials_.begin(), partials_.end(), [](const auto& a, const auto& b) {
        return a.second.last_heard < b.second.last_heard;
      }));
    }
    Partial fresh{std::string(channel),
                  std::vector<std::uint8_t>(total),
                  std::vector<bool>(static_cast<std::size_t>(piece.n_chunks)),
                  piece.n_chunks,
                  -1,
                  false,
                  now,
                  now,
                  options_.repair_after};
    it = partials_.emplace(key, std::move(fresh)).first;
    partial_bytes_ += total;
  }
  Partial& partial = it->second;
  const auto index = static_cast<std::size_t>(piece.index);
  if (partial.bytes.size() != total ||
      partial.have.size() != static_cast<std::size_t>(piece.n_chunks) ||
      partial.channel != channel || partial.have[index]) {
    return;
  }
  std::copy(piece.data.begin(), piece.data.end(),
            partial.bytes.begin() + static_cast<std::ptrdiff_t>(piece.offset));
  partial.have[index] = true;
  partial.highest = std::max(partial.highest, piece.index);
  partial.last_heard = now;
  partial.ask_every = options_.repair_after;
  if (--partial.missing > 0) return;
  const std::string name = partial.channel;
  std::vector<std::uint8_t> whole = std::move(partial.bytes);
  partial_bytes_ -= whole.size();
  partials_.erase(it);
  done_.push_back(key);
  if (done_.size() > kDoneKept) done_.pop_front();
  if (handler_) {
    ++delivered_;
    handler_(name, whole);
  }
}

void ChunkedTransport::OnRequest(std::span<const std::uint8_t> data) {
  cosim_chunk_request_t request;
  if (!DecodeAs(data, &request) || request.origin != origin_) return;
  auto sent = std::find_if(sent_.begin(), sent_.end(),
                           [&](const Sent& s) { return s.message == request.message; });
  if (sent == sent_.end()) return;
  // A piece sent within repair_after answers this request already (several receivers
  // lose the same pieces).
  const auto recent = Clock::now() - options_.repair_after;
  const std::size_t most = std::max<std::size_t>(1, options_.window_bytes / options_.chunk_bytes);
  std::vector<std::int32_t> indices;
  for (std::int32_t index : request.indices) {
    if (index < 0 || index >= sent->n_chunks || indices.size() >= most) continue;
    if (sent->sent[static_cast<std::size_t>(index)] > recent) continue;
    indices.push_back(index);
  }
  pieces_resent_ += static_cast<std::int64_t>(indices.size());
  SendPieces(*sent, indices, false);
}

void ChunkedTransport::AskForMissing() {
  const auto now = Clock::now();
  const std::size_t most = std::max<std::size_t>(1, options_.window_bytes / options_.chunk_bytes);
  for (auto it = partials_.begin(); it != partials_.end();) {
    auto here = it++;
    Partial& partial = here->second;
    const auto silence = now - partial.last_heard;
    if (silence > options_.give_up_after) {
      Forget(here);
      continue;
    }
    if (silence < options_.repair_after || now - partial.last_asked < partial.ask_every) continue;
    // Before the last piece heard, a gap is a loss; past it the first send may still be going on.
    const bool tail = partial.asked_tail || silence >= options_.tail_after;
    const auto end = tail ? static_cast<std::int32_t>(partial.have.size()) : partial.highest;
    cosim_chunk_request_t request;
    request.origin = here->first.first;
    request.message = here->first.second;
    for (std::int32_t i = 0; i < end && request.indices.size() < most; ++i) {
      if (!partial.have[static_cast<std::size_t>(i)]) request.indices.push_back(i);
    }
    if (request.indices.empty()) continue;
    request.n_indices = static_cast<std::int32_t>(request.indices.size());
    partial.asked_tail = tail;
    partial.last_asked = now;
    partial.ask_every = std::min<Clock::duration>(2 * partial.ask_every, options_.tail_after);
    inner_->Publish(partial.channel + std::string(kRequestSuffix), Encode(request));
  }
}

void ChunkedTransport::Forget(std::map<Key, Partial>::iterator it) {
  partial_bytes_ -= it->second.bytes.size();
  partials_.erase(it);
}

int ChunkedTransport::Poll(std::chrono::microseconds timeout) {
  delivered_ = 0;
  const auto until = Clock::now() + timeout;
  while (true) {
    auto left =
        std::max(std::chrono::duration_cast<std::chrono::microseconds>(until - Clock::now()),
                 std::chrono::microseconds(0));
    inner_->Poll(partials_.empty() ? left : std::min(left, options_.repair_after));
    AskForMissing();
    if (delivered_ > 0 || Clock::now() >= until) return delivered_;
  }
}

int ChunkedTransport::PollFor(std::chrono::microseconds timeout, int control_messages) {
  if (!partials_.empty()) return Poll(timeout);
  delivered_ = 0;
  inner_->PollFor(timeout, control_messages);
  AskForMissing();
  return delivered_;
}

std::unique_ptr<Transport> WithChunking(std::unique_ptr<Transport> inner,
                                        std::size_t threshold_bytes) {
  ChunkingOptions options;
  if (threshold_bytes > 0) {
    options.threshold_bytes = threshold_bytes;
    options.chunk_bytes = std::min(options.chunk_bytes, threshold_bytes);
  }
  return std::make_unique<ChunkedTransport>(std::move(inner), options);
}

}  // namespace swarmsim::cosim
