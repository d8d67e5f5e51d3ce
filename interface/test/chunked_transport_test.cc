// Large messages over a datagram bus: chunked, paced, reassembled, repaired on
// request; small ones untouched. In memory (cheap, single thread) and over LCM
// with a receive buffer far smaller than the message.
#include "swarmsim/cosim/chunked_transport.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "swarmsim/cosim/lcm_transport.h"
#include "swarmsim/cosim/lossy_transport.h"
#include "swarmsim/cosim/memory_transport.h"

namespace swarmsim::cosim {
namespace {

using namespace std::chrono_literals;
using Bytes = std::vector<std::uint8_t>;
using Clock = std::chrono::steady_clock;

Bytes Pattern(std::size_t size, unsigned salt) {
  Bytes bytes(size);
  for (std::size_t i = 0; i < size; ++i) bytes[i] = static_cast<std::uint8_t>(i * 31 + i / 4096 + salt);
  return bytes;
}

// Records every (channel, bytes) a transport hands on.
struct Received {
  std::vector<std::pair<std::string, Bytes>> messages;
  void Attach(Transport& t) {
    t.SetHandler([this](std::string_view channel, std::span<const std::uint8_t> data) {
      messages.emplace_back(channel, Bytes(data.begin(), data.end()));
    });
  }
};

// Polls `receiver` and `sender` in turn until `received` holds `count` messages or `limit` passes.
void Exchange(Transport& sender, Transport& receiver, const Received& received, std::size_t count,
              std::chrono::milliseconds limit) {
  const auto until = Clock::now() + limit;
  while (received.messages.size() < count && Clock::now() < until) {
    receiver.Poll(1ms);
    sender.Poll(0us);
  }
}

ChunkingOptions Fast() {
  ChunkingOptions options;
  options.rate_bytes_per_s = 64.0 * (1 << 30);  // memory: no need to pace
  return options;
}

TEST(ChunkedTransport, SmallMessagesGoOnTheWireExactlyAsBefore) {
  MemoryBus bus;
  ChunkedTransport sender(bus.Connect(), Fast());
  std::unique_ptr<Transport> wire = bus.Connect();
  Received seen;
  seen.Attach(*wire);
  const Bytes at_threshold = Pattern(Fast().threshold_bytes, 1);
  sender.Publish("SWARMSIM/r/RADIO_RX", at_threshold);
  wire->Poll(0us);
  EXPECT_EQ(seen.messages, (std::vector<std::pair<std::string, Bytes>>{{"SWARMSIM/r/RADIO_RX", at_threshold}}));
}

TEST(ChunkedTransport, ALargeMessageTravelsInPiecesAndArrivesWhole) {
  MemoryBus bus;
  ChunkedTransport sender(bus.Connect(), Fast());
  ChunkedTransport receiver(bus.Connect(), Fast());
  std::unique_ptr<Transport> wire = bus.Connect();
  Received got, seen;
  got.Attach(receiver);
  seen.Attach(*wire);
  const Bytes big = Pattern(Fast().threshold_bytes + 17, 2);  // 16 pieces and 17 bytes
  sender.Publish("SWARMSIM/r/RADIO_RX", big);
  EXPECT_EQ(receiver.Poll(0us), 1);
  ASSERT_EQ(got.messages.size(), 1u);
  EXPECT_EQ(got.messages[0].first, "SWARMSIM/r/RADIO_RX");
  EXPECT_TRUE(got.messages[0].second == big);
  wire->Poll(0us);
  ASSERT_EQ(seen.messages.size(), Fast().threshold_bytes / Fast().chunk_bytes + 1);
  for (const auto& [channel, bytes] : seen.messages) {
    EXPECT_EQ(channel, "SWARMSIM/r/RADIO_RX/CHUNK");
    EXPECT_LE(bytes.size(), Fast().chunk_bytes + 100);
  }
}

TEST(ChunkedTransport, LostPiecesAreAskedForAgainAndTwoPublishersNeverMix) {
  MemoryBus bus;
  ChunkedTransport a(bus.Connect(), Fast());
  ChunkedTransport b(bus.Connect(), Fast());
  ChunkedTransport receiver(std::make_unique<LossyTransport>(bus.Connect(), 0.3, 7, 1), Fast());
  Received got;
  got.Attach(receiver);
  const Bytes from_a = Pattern(40 * Fast().chunk_bytes, 3), from_b = Pattern(40 * Fast().chunk_bytes, 4);
  a.Publish("SWARMSIM/r/EVENTS", from_a);
  b.Publish("SWARMSIM/r/EVENTS", from_b);
  const auto until = Clock::now() + 5s;
  while (got.messages.size() < 2 && Clock::now() < until) {
    receiver.Poll(1ms);
    a.Poll(0us);
    b.Poll(0us);
  }
  ASSERT_EQ(got.messages.size(), 2u);
  EXPECT_TRUE(got.messages[0].second == from_a || got.messages[1].second == from_a);
  EXPECT_TRUE(got.messages[0].second == from_b || got.messages[1].second == from_b);
  EXPECT_GT(a.pieces_resent() + b.pieces_resent(), 0);
}

TEST(ChunkedTransport, AMessageLostWholeIsRecoveredWhenPublishedAgain) {
  MemoryBus bus;
  ChunkedTransport sender(bus.Connect(), Fast());
  std::unique_ptr<Transport> receiver_wire = bus.Connect();
  const Bytes big = Pattern(30 * Fast().chunk_bytes, 5);
  sender.Publish("SWARMSIM/r/RADIO_RX", big);  // before the receiver listens: lost whole
  receiver_wire->Poll(0us);
  ChunkedTransport receiver(std::move(receiver_wire), Fast());
  Received got;
  got.Attach(receiver);
  sender.Publish("SWARMSIM/r/RADIO_RX", big);  // a RESEND: only its first piece goes out again
  Exchange(sender, receiver, got, 1, 5s);
  ASSERT_EQ(got.messages.size(), 1u);
  EXPECT_TRUE(got.messages[0].second == big);
}

// Over LCM, on loopback (ctest runs this in its own network namespace).
constexpr const char* kSmallBufferUrl = "udpm://239.255.76.67:7993?ttl=0&recv_buf_size=262144";

std::string Channel(std::string_view what) {
  return "SWARMSIM/chunktest" + std::to_string(::getpid()) + "/" + std::string(what);
}

void SendOverLcm(double loss) {
  ChunkedTransport sender(std::make_unique<LcmTransport>(kSmallBufferUrl));
  std::unique_ptr<Transport> wire = std::make_unique<LcmTransport>(kSmallBufferUrl);
  if (loss > 0) wire = std::make_unique<LossyTransport>(std::move(wire), loss, 11, 2);
  ChunkedTransport receiver(std::move(wire));
  Received got;
  got.Attach(receiver);
  const std::string channel = Channel("RADIO_RX");
  receiver.Subscribe(channel);
  const Bytes big = Pattern(std::size_t{32} << 20, 6);
  sender.Publish(channel, big);
  Exchange(sender, receiver, got, 1, 20s);
  ASSERT_EQ(got.messages.size(), 1u);
  EXPECT_EQ(got.messages[0].first, channel);
  EXPECT_TRUE(got.messages[0].second == big);
}

TEST(ChunkedTransport, A32MiBMessageCrossesLcmWithA256KiBReceiveBuffer) { SendOverLcm(0); }

TEST(ChunkedTransport, A32MiBMessageCrossesLcmWhenAFifthOfThePiecesIsLost) { SendOverLcm(0.2); }

}  // namespace
}  // namespace swarmsim::cosim
