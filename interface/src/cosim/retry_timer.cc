#include "swarmsim/cosim/retry_timer.h"

#include <algorithm>

namespace swarmsim::cosim {

namespace {
// Weight of the newest answer time in the moving average (1 / kNewestWeight).
constexpr int kNewestWeight = 8;
// An answer that needed a retry raises the estimate by 1 / kRetriedGrowth.
constexpr int kRetriedGrowth = 32;
}  // namespace

RetryTimer::RetryTimer(std::chrono::microseconds longest_first, std::chrono::microseconds longest)
    : longest_first_(longest_first),
      longest_(longest),
      answer_time_(longest_first / kAnswerTimes) {}

std::chrono::nanoseconds RetryTimer::FirstWait() const {
  return std::clamp<std::chrono::nanoseconds>(kAnswerTimes * answer_time_, kShortestFirst,
                                              std::max(kShortestFirst, longest_first_));
}

void RetryTimer::Start(Clock::time_point now) {
  started_ = now;
  wait_ = FirstWait();
  deadline_ = now + wait_;
}

bool RetryTimer::Due(Clock::time_point now) {
  if (now < deadline_) return false;
  ++retries_;
  wait_ = std::min<std::chrono::nanoseconds>(2 * wait_, longest_);
  deadline_ = now + wait_;
  return true;
}

void RetryTimer::Answered(Clock::time_point now) {
  if (deadline_ == started_ + FirstWait()) {
    answer_time_ += (now - started_ - answer_time_) / kNewestWeight;
  } else {
    // Asked again: the time includes the wait for a lost message, not an answer time
    // (so the losses would inflate the estimate); only nudge it up, in case every
    // answer now comes after the first wait.
    answer_time_ += answer_time_ / kRetriedGrowth;
  }
}

}  // namespace swarmsim::cosim
