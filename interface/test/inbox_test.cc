#include "swarmsim/cosim/inbox.h"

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
