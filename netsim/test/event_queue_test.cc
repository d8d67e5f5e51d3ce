#include "swarmsim/netsim/event_queue.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace swarmsim::netsim {
namespace {

TEST(EventQueue, OrdersByTimeThenScheduleOrder) {
  EventQueue<int> q;
  q.Schedule(30, 1);
  q.Schedule(10, 2);
  q.Schedule(10, 3);
  q.Schedule(20, 4);
  q.Schedule(10, 5);
  std::vector<int> order;
  while (q.NextTime() != kNeverNs) order.push_back(q.Pop().payload);
  EXPECT_EQ(order, (std::vector<int>{2, 3, 5, 4, 1}));
  EXPECT_EQ(q.Now(), 30);
}

TEST(EventQueue, CancelledEventsNeverRun) {
  EventQueue<int> q;
  q.Schedule(10, 1);
  const EventHandle h = q.Schedule(5, 2);
  q.Schedule(5, 3);
  q.Cancel(h);
  q.Cancel(EventHandle{});  // empty handle: no effect
  std::vector<int> order;
  while (q.NextTime() != kNeverNs) order.push_back(q.Pop().payload);
  EXPECT_EQ(order, (std::vector<int>{3, 1}));
}

// A batch runs exactly as the same events scheduled one by one: by time, ties
// in scheduling order, interleaved with single events, cancellations and
// events scheduled while the batch is being popped.
TEST(EventQueue, ABatchRunsAsItsEventsScheduledOneByOne) {
  EventQueue<int> one, batched;
  std::vector<EventQueue<int>::Event> batch;
  std::uint64_t x = 12345;
  const auto next = [&x](int n) {  // small pseudo-random numbers: many ties
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<int>((x >> 33) % static_cast<std::uint64_t>(n));
  };
  std::vector<EventHandle> handles_one, handles_batched;
  int payload = 0;
  for (int round = 0; round < 50; ++round) {
    const TimeNs base = 10 * round;
    for (int k = 0, n = next(6); k < n; ++k) {  // single events, some cancelled later
      const TimeNs t = base + next(20);
      handles_one.push_back(one.Schedule(t, payload));
      handles_batched.push_back(batched.Schedule(t, payload));
      ++payload;
    }
    const int n = next(30);  // one batch
    const std::uint64_t first = batched.TakeUids(static_cast<std::uint64_t>(n));
    for (int k = 0; k < n; ++k) {
      const TimeNs t = base + next(20);
      one.Schedule(t, payload);
      batch.push_back({t, first + static_cast<std::uint64_t>(k), payload});
      ++payload;
    }
    std::sort(batch.begin(), batch.end(), [](const auto& a, const auto& b) {
      return a.t_ns != b.t_ns ? a.t_ns < b.t_ns : a.uid < b.uid;
    });
    batched.ScheduleSorted(batch);
    EXPECT_TRUE(batch.empty());
    if (round % 3 == 0 && !handles_one.empty()) {
      const std::size_t i = static_cast<std::size_t>(next(static_cast<int>(handles_one.size())));
      one.Cancel(handles_one[i]);
      batched.Cancel(handles_batched[i]);
    }
  }
  EXPECT_EQ(one.ScheduledCount(), batched.ScheduledCount());
  std::vector<int> a, b;
  while (one.NextTime() != kNeverNs) {
    ASSERT_EQ(one.NextTime(), batched.NextTime());
    const auto e = one.Pop();
    a.push_back(e.payload);
    b.push_back(batched.Pop().payload);
    if (e.payload % 7 == 0) {  // an event scheduled while popping, tied with others
      one.Schedule(e.t_ns + 1, 100000 + e.payload);
      batched.Schedule(e.t_ns + 1, 100000 + e.payload);
    }
  }
  EXPECT_EQ(batched.NextTime(), kNeverNs);
  EXPECT_GT(a.size(), 500u);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace swarmsim::netsim
