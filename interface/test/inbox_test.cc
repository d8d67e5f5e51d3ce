#include "swarmsim/cosim/inbox.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace swarmsim::cosim {
namespace {

Message Make(std::string channel, std::int64_t t_ns, std::int32_t sender, std::int64_t step,
             std::int32_t seq) {
  return Message{std::move(channel), cosim_header_t{t_ns, sender, step, seq}, {}};
}

TEST(Inbox, OrdersByTimestampSenderSequenceNeverByArrival) {
  Inbox inbox(9);
  inbox.Watch("A");
  inbox.Add(Make("A", 20, 1, 0, 2));
  inbox.Add(Make("A", 10, 2, 0, 0));
  inbox.Add(Make("A", 10, 1, 0, 0));
  inbox.Add(Make("A", 20, 1, 0, 1));
  Inputs inputs = inbox.Take(0);
  const auto& got = inputs.On("A");
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].header.sender, 1);
  EXPECT_EQ(got[0].header.t_ns, 10);
  EXPECT_EQ(got[1].header.sender, 2);
  EXPECT_EQ(got[2].header.seq, 1);
  EXPECT_EQ(got[2].header.t_ns, 20);
  EXPECT_EQ(got[3].header.seq, 2);
}

TEST(Inbox, DropsDuplicatesOwnUnwatchedAndStale) {
  Inbox inbox(3);
  inbox.Watch("A");
  EXPECT_TRUE(inbox.Add(Make("A", 0, 1, 4, 0)));
  EXPECT_FALSE(inbox.Add(Make("A", 0, 1, 4, 0)));  // duplicate
  EXPECT_FALSE(inbox.Add(Make("A", 0, 3, 4, 0)));  // own
  EXPECT_FALSE(inbox.Add(Make("B", 0, 1, 4, 0)));  // not watched
  inbox.Take(4);
  EXPECT_FALSE(inbox.Add(Make("A", 0, 1, 4, 1)));  // step already consumed
  EXPECT_TRUE(inbox.Add(Make("A", 0, 1, 5, 0)));
}

TEST(Inbox, ReportsWhatTheManifestAnnouncedAndDidNotArrive) {
  Inbox inbox(3);
  inbox.Watch("A");
  inbox.Add(Make("A", 0, 1, 7, 0));
  inbox.Add(Make("A", 0, 1, 7, 2));
  Manifest manifest{{1, "A", 4}, {2, "A", 0}, {3, "A", 5}, {1, "B", 2}};
  auto missing = inbox.MissingFor(7, manifest);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0].sender, 1);
  EXPECT_EQ(missing[0].seqs, (std::vector<std::int32_t>{1, 3}));
}

}  // namespace
}  // namespace swarmsim::cosim

namespace swarmsim::cosim {
namespace {

// A string field whose length field says 0 (LCM counts the terminating NUL, so a real
// string says >= 1): LCM's generated decoder throws std::length_error on it.
std::vector<std::uint8_t> CountWithChannelLength(std::int32_t length) {
  cosim_count_t count{};
  count.channel = "STATE";
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(count.getEncodedSize()));
  count.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  const std::size_t at = 8 + 4;  // after the fingerprint and sender
  for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<std::uint8_t>(length >> (24 - 8 * i));
  return bytes;
}

TEST(DecodeAs, RejectsAStringOfLengthZeroOrNegative) {
  cosim_count_t count;
  EXPECT_TRUE(DecodeAs(std::span<const std::uint8_t>(CountWithChannelLength(6)), &count));
  EXPECT_EQ(count.channel, "STATE");
  EXPECT_FALSE(DecodeAs(std::span<const std::uint8_t>(CountWithChannelLength(0)), &count));
  EXPECT_FALSE(DecodeAs(std::span<const std::uint8_t>(CountWithChannelLength(-7)), &count));
  const Message m{"COUNT", {}, CountWithChannelLength(0)};
  EXPECT_THAT([&] { m.Decode<cosim_count_t>(); },
              testing::ThrowsMessage<std::runtime_error>(
                  testing::StrEq("message on COUNT is not a cosim_count_t")));
}

}  // namespace
}  // namespace swarmsim::cosim
