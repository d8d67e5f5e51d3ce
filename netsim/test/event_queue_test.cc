#include "swarmsim/netsim/event_queue.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace swarmsim::netsim
