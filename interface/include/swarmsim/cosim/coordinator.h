// The co-simulation coordinator: publishes STEP k, waits for every READY k,
// re-publishes what got lost, and fails the run, naming the participant, when
// one stays silent. It also observes data channels for the run's outputs.
//
// Subscribes: HELLO, READY, observed data channels. Publishes: STEP, RESEND.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmsim/cosim/inbox.h"
#include "swarmsim/cosim/participant.h"
#include "swarmsim/cosim/retry_timer.h"
#include "swarmsim/cosim/transport.h"
#include "swarmsim/cosim_ready_t.hpp"

namespace swarmsim::cosim {

/// One participant the coordinator waits for.
struct ParticipantInfo {
  std::int32_t id;        ///< >= 1
  std::string name;       ///< for messages
  bool finisher = false;  ///< the run may end early once every finisher reports done
};

/// Settings of the coordinator.
struct CoordinatorOptions {
  std::string run_id;                                   ///< run id carried by every channel
  std::vector<ParticipantInfo> participants;            ///< everyone who must answer READY
  std::int64_t step_ns = 10'000'000;                    ///< exchange step [ns]
  std::int64_t end_ns = 0;                              ///< sim time at which the run ends [ns]
  bool end_when_done = true;                            ///< end early once every finisher is done
  std::chrono::milliseconds participant_timeout{3000};  ///< silence that fails the run
  std::chrono::milliseconds startup_timeout{30000};     ///< time to wait for every HELLO
  std::chrono::microseconds retry_interval{2000};       ///< longest first retry delay (RetryTimer)
  double realtime_factor = 0;                           ///< >0: hold sim time to wall time x factor
  std::vector<std::string> observe;                     ///< data channels handed to on_step
  bool observe_all = false;                             ///< hand every data channel to on_step
};

/// The run cannot go on; `participant` names who is to blame ("" if nobody).
class RunFailure : public std::runtime_error {
 public:
  RunFailure(std::string who, const std::string& reason)
      : std::runtime_error(reason), participant(std::move(who)) {}
  std::string participant;  ///< name of the failed participant, or ""
};

/// How a run ended.
struct RunResult {
  std::int64_t steps = 0;                        ///< steps completed
  std::int64_t sim_end_ns = 0;                   ///< sim time reached [ns]
  bool ended_early = false;                      ///< every finisher reported done before end_ns
  std::map<std::int32_t, std::int64_t> busy_ns;  ///< model wall time per participant id [ns]
};

/// Drives the lockstep of one run.
class Coordinator {
 public:
  /// `transport` must outlive the coordinator.
  Coordinator(CoordinatorOptions options, Transport& transport);

  /// Called once per completed step with the observed channels' messages of that step.
  std::function<void(const Window&, const Inputs&)> on_step;
  /// Called between polls; may throw RunFailure (a participant died, Ctrl-C, ...).
  std::function<void()> on_poll;

  /// Runs every step to the end. Throws RunFailure.
  RunResult Run();

  /// Publishes STOP until `finished()` is true or `timeout` has passed.
  void Stop(const std::function<bool()>& finished, std::chrono::milliseconds timeout);

  /// Process id each participant reported in its HELLO, by id.
  const std::map<std::int32_t, std::int64_t>& pids() const { return pids_; }

  /// Model wall time of each participant so far, by id [ns] (READY's busy_ns summed).
  const std::map<std::int32_t, std::int64_t>& busy_ns() const { return busy_ns_; }
  /// STEPs re-published because READYs were overdue, so far.
  std::int64_t step_retries() const { return step_retry_.retries(); }
  /// RESEND requests published so far (one per sender and channel asked).
  std::int64_t resend_requests() const { return resend_requests_; }

  /// Longest wait between two re-publications of a STEP.
  static constexpr std::chrono::microseconds kLongestStepRetry{500'000};
  /// Longest wait between two requests for the same missing messages.
  static constexpr std::chrono::microseconds kLongestResendRetry{100'000};

 private:
  void OnMessage(std::string_view channel, std::span<const std::uint8_t> data);
  void WaitForHellos();
  void PublishStep(const Window& window, std::int8_t command, const Manifest& manifest);
  void WaitForReadies(const Window& window, std::int8_t command, const Manifest& manifest);
  void WaitForData(std::int64_t step, const Manifest& manifest);
  void Pace(std::int64_t t_ns, std::chrono::steady_clock::time_point wall_start);
  const std::string& NameOf(std::int32_t id) const;
  // One poll of the bus (sleeping until `control_messages` control messages may
  // have come, see Transport::PollFor; 0: until any message, data included, comes),
  // then on_poll.
  void PollOnce(std::chrono::microseconds timeout, int control_messages = 1);

  CoordinatorOptions options_;
  Transport& transport_;
  std::string prefix_;
  Inbox inbox_;
  std::map<std::int32_t, std::int64_t> pids_;
  std::map<std::int32_t, std::int64_t> busy_ns_;  // model wall time so far, by participant id
  std::int64_t current_step_ = -1;
  std::map<std::int32_t, cosim_ready_t> readies_;
  RetryTimer step_retry_;    // re-publishes STEP while READYs are overdue
  RetryTimer resend_retry_;  // asks again for observed data that stays missing
  std::int64_t resend_requests_ = 0;
};

}  // namespace swarmsim::cosim
