// The retry schedule: the first wait follows the recent answer time (a lost
// message costs about one more answer time), bounded, and doubles while no answer comes.
#include "swarmsim/cosim/retry_timer.h"

#include <gtest/gtest.h>

namespace swarmsim::cosim {
namespace {

using namespace std::chrono_literals;
using Clock = RetryTimer::Clock;

// Answers `n` requests, each after `answer`, starting at `t`; returns the time after the last.
Clock::time_point AnswerEach(RetryTimer& timer, Clock::time_point t, int n,
                             Clock::duration answer) {
  for (int i = 0; i < n; ++i) {
    timer.Start(t);
    t += answer;
    timer.Answered(t);
  }
  return t;
}

TEST(RetryTimer, FirstRetryComesAfterTwiceTheRecentAnswerTime) {
  RetryTimer timer(2000us, 500ms);
  Clock::time_point t = AnswerEach(timer, Clock::time_point{}, 100, 150us);
  timer.Start(t);
  const auto first = timer.deadline() - t;
  EXPECT_GE(first, 295us);
  EXPECT_LE(first, 310us);  // not the 2 ms bound
  EXPECT_FALSE(timer.Due(t + 290us));
  EXPECT_TRUE(timer.Due(timer.deadline()));
  EXPECT_EQ(timer.retries(), 1);
  EXPECT_EQ(timer.deadline() - (t + first), 2 * first);  // the wait doubles
}

// An answer that came only after a retry (its time is mostly the wait for a lost
// message) barely moves the estimate: a 5 % loss does not slow the next retries.
TEST(RetryTimer, RetriedAnswersDoNotInflateTheEstimate) {
  RetryTimer timer(2000us, 500ms);
  Clock::time_point t = AnswerEach(timer, Clock::time_point{}, 100, 150us);
  for (int i = 0; i < 3; ++i) {
    timer.Start(t);
    t = timer.deadline();
    ASSERT_TRUE(timer.Due(t));
    t += 150us;
    timer.Answered(t);
  }
  timer.Start(t);
  EXPECT_LE(timer.deadline() - t, 330us);  // 3 % more per retried answer, not 2.6x
}

TEST(RetryTimer, FirstWaitStaysWithinItsBounds) {
  RetryTimer slow(2000us, 500ms);
  Clock::time_point t = AnswerEach(slow, Clock::time_point{}, 100, 50ms);
  slow.Start(t);
  EXPECT_EQ(slow.deadline() - t, 2000us);
  RetryTimer fast(2000us, 500ms);
  t = AnswerEach(fast, t, 100, 1us);
  fast.Start(t);
  EXPECT_EQ(fast.deadline() - t, RetryTimer::kShortestFirst);
}

TEST(RetryTimer, WaitsDoubleUpToTheLongest) {
  RetryTimer timer(2000us, 5ms);
  Clock::time_point t{};
  timer.Start(t);
  for (int i = 0; i < 10; ++i) {
    t = timer.deadline();
    ASSERT_TRUE(timer.Due(t));
  }
  EXPECT_EQ(timer.deadline() - t, 5ms);
}

}  // namespace
}  // namespace swarmsim::cosim
