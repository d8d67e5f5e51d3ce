// When to ask again for an answer that may have been lost: the READYs of a
// STEP, the messages of a RESEND. A lost request or answer is only noticed by
// its answer not coming, so the first wait is twice the recent answer time (a
// lost message then costs about one more answer time, not a fixed timeout),
// never longer than a configured bound, and the waits double while nothing
// comes.
#pragma once

#include <chrono>
#include <cstdint>

namespace swarmsim::cosim {

/// Retry schedule of one kind of request, learning its answer time across requests.
class RetryTimer {
 public:
  using Clock = std::chrono::steady_clock;

  /// First wait at most `longest_first`; the waits double up to `longest`.
  RetryTimer(std::chrono::microseconds longest_first, std::chrono::microseconds longest);

  /// The request went out at `now`: the first wait starts.
  void Start(Clock::time_point now);
  /// True if the current wait is over at `now`: the caller asks again, and the next wait,
  /// twice as long, starts.
  bool Due(Clock::time_point now);
  /// When the current wait ends.
  Clock::time_point deadline() const { return deadline_; }
  /// The answer was complete at `now`: its time since Start() joins the estimate if it
  /// came without a retry (else the estimate only grows a little).
  void Answered(Clock::time_point now);
  /// Requests repeated because their wait ran out (Due() returned true), in total.
  std::int64_t retries() const { return retries_; }

  /// First wait in multiples of the recent answer time.
  static constexpr int kAnswerTimes = 2;
  /// Shortest first wait (below it a retry races the answer on a busy machine).
  static constexpr std::chrono::microseconds kShortestFirst{100};

 private:
  std::chrono::nanoseconds FirstWait() const;

  std::chrono::microseconds longest_first_;
  std::chrono::microseconds longest_;
  std::chrono::nanoseconds answer_time_;  // moving average of the answer times
  std::chrono::nanoseconds wait_{0};      // the current wait
  Clock::time_point started_{};
  Clock::time_point deadline_{};
  std::int64_t retries_ = 0;
};

}  // namespace swarmsim::cosim
