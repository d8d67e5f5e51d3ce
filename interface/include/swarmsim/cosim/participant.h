// A co-simulation participant: the STEP/READY lockstep (docs/cosim.md).
//
// On STEP k the participant makes sure it holds every message that the others
// published in step k-1 on the channels it reads (asking for resends of what
// the manifest announces and it lacks), hands them to its model sorted by
// (t_ns, sender, seq), lets the model advance through [t_k, t_k + step) and
// publish, then answers READY k with its per-channel counts.
//
// Subscribes: STEP, RESEND, and the model's data channels. Publishes: HELLO,
// READY, the model's data channels, METRICS (in the FINISH step).
#pragma once

#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "swarmsim/cosim/inbox.h"
#include "swarmsim/cosim/outbox.h"
#include "swarmsim/cosim/retry_timer.h"
#include "swarmsim/cosim/transport.h"
#include "swarmsim/cosim_step_t.hpp"

namespace swarmsim::cosim {

/// The window a step covers.
struct Window {
  std::int64_t step = 0;        ///< step index k, from 0
  std::int64_t t_begin_ns = 0;  ///< window start [ns]
  std::int64_t t_end_ns = 0;    ///< window end, exclusive [ns]
  bool final = false;           ///< the last window of the run
};

/// What a participant simulates. Implementations hold their own state.
class Model {
 public:
  virtual ~Model() = default;
  /// Short names of the data channels the model reads.
  virtual std::vector<std::string> Subscriptions() const = 0;
  /// Advances through `window`, given what others published in the previous step.
  virtual void Step(const Window& window, const Inputs& inputs, Outbox& out) = 0;
  /// True once the model has nothing more to do (lets a run end early).
  virtual bool Done() const { return false; }
  /// Summary metrics, a JSON object, published once after the final window.
  virtual nlohmann::json Metrics() const { return nlohmann::json::object(); }
};

/// Settings of one participant process.
struct ParticipantOptions {
  std::string name;     ///< as in the scenario, e.g. "engine"
  std::int32_t id = 1;  ///< participant id, >= 1 (0 is the coordinator)
  std::string run_id;   ///< run id carried by every channel name
  /// Silence of the coordinator after which the participant gives up.
  std::chrono::milliseconds coordinator_timeout{10000};
  /// Longest first delay before a resend request is repeated (RetryTimer; the delays
  /// double up to Participant::kLongestResendRetry).
  std::chrono::microseconds retry_interval{2000};
};

/// Thrown when the run cannot go on (coordinator silent, data lost for good).
class ParticipantError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs one model in lockstep with the coordinator.
class Participant {
 public:
  /// `transport` must outlive the participant.
  Participant(ParticipantOptions options, Transport& transport);

  /// Runs until the coordinator says STOP. Throws ParticipantError.
  void Run(Model& model);

  /// Steps answered with READY so far.
  std::int64_t steps_done() const { return completed_ + 1; }
  /// RESEND requests published so far (one per sender and channel asked).
  std::int64_t resend_requests() const { return resend_requests_; }

  /// Longest wait between two requests for the same missing messages.
  static constexpr std::chrono::microseconds kLongestResendRetry{100'000};

 private:
  void OnMessage(std::string_view channel, std::span<const std::uint8_t> data);
  void GatherInputs(const cosim_step_t& step);
  void Advance(Model& model, const cosim_step_t& step);
  void PublishHello();
  void PublishReady();

  ParticipantOptions options_;
  Transport& transport_;
  std::string prefix_;
  Inbox inbox_;
  Outbox outbox_;
  std::int64_t completed_ = -1;  // last step answered with READY
  bool stop_ = false;
  std::vector<std::uint8_t> last_ready_;  // encoded READY of `completed_`, for re-publishing
  std::vector<cosim_step_t> steps_;       // STEPs received and not yet handled
  std::chrono::steady_clock::time_point last_heard_;
  RetryTimer resend_retry_;  // asks again for inputs that stay missing
  std::int64_t resend_requests_ = 0;
};

}  // namespace swarmsim::cosim
