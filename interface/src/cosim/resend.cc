#include "resend.h"

#include <algorithm>

namespace swarmsim::cosim {

std::int64_t RequestResend(Transport& transport, const std::string& prefix, std::int32_t requester,
                           std::int64_t step, const std::vector<Missing>& missing) {
  for (const Missing& m : missing) {
    cosim_resend_t request;
    request.requester = requester;
    request.sender = m.sender;
    request.step = step;
    request.channel = m.channel;
    request.n_seqs = static_cast<std::int32_t>(m.seqs.size());
    request.seqs = m.seqs;
    transport.Publish(prefix + "RESEND", Encode(request));
  }
  return static_cast<std::int64_t>(missing.size());
}

std::int64_t RecoverMissing(Transport& transport, const std::string& prefix, std::int32_t requester,
                            std::int64_t step, RetryTimer& timer, const ResendWait& wait) {
  using Clock = RetryTimer::Clock;
  std::vector<Missing> missing = wait.missing();
  if (missing.empty()) return 0;
  const auto since = Clock::now();
  std::int64_t requests = RequestResend(transport, prefix, requester, step, missing);
  timer.Start(since);
  while (true) {
    const auto left = std::chrono::ceil<std::chrono::microseconds>(timer.deadline() - Clock::now());
    wait.poll(std::max(left, std::chrono::microseconds(0)));
    missing = wait.missing();
    const auto now = Clock::now();
    if (missing.empty()) {
      timer.Answered(now);
      return requests;
    }
    if (now - since > wait.patience) wait.give_up(missing.front());
    if (timer.Due(now)) requests += RequestResend(transport, prefix, requester, step, missing);
  }
}

}  // namespace swarmsim::cosim
