#include "swarmsim/cosim/coordinator.h"

#include <algorithm>
#include <thread>

#include "resend.h"
#include "swarmsim/cosim_hello_t.hpp"
#include "swarmsim/cosim_step_t.hpp"
#include "swarmsim/interface/channels.h"

namespace swarmsim::cosim {

using Clock = std::chrono::steady_clock;

namespace {
std::string Seconds(std::chrono::milliseconds d) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", d.count() / 1000.0);
  return text;
}
}  // namespace

Coordinator::Coordinator(CoordinatorOptions options, Transport& transport)
    : options_(std::move(options)),
      transport_(transport),
      prefix_(channels::Prefix(options_.run_id)),
      inbox_(0),
      step_retry_(options_.retry_interval, kLongestStepRetry),
      resend_retry_(options_.retry_interval, kLongestResendRetry) {
  if (options_.observe_all) inbox_.WatchAll();
  for (const std::string& channel : options_.observe) inbox_.Watch(channel);
  transport_.Subscribe(prefix_ + std::string(channels::kHello));
  transport_.Subscribe(prefix_ + std::string(channels::kReady));
  if (options_.observe_all) {
    // Every data channel (STEP and RESEND are the coordinator's own or not for it, and
    // are dropped by OnMessage).
    transport_.Subscribe(prefix_ + ".*");
  } else {
    for (const std::string& channel : options_.observe) transport_.Subscribe(prefix_ + channel);
  }
  transport_.SetHandler([this](std::string_view channel, std::span<const std::uint8_t> data) {
    OnMessage(channel, data);
  });
}

const std::string& Coordinator::NameOf(std::int32_t id) const {
  static const std::string kUnknown = "unknown participant";
  for (const ParticipantInfo& p : options_.participants) {
    if (p.id == id) return p.name;
  }
  return kUnknown;
}

void Coordinator::OnMessage(std::string_view channel, std::span<const std::uint8_t> data) {
  if (!channel.starts_with(prefix_)) return;
  std::string_view name = channel.substr(prefix_.size());
  if (name == channels::kHello) {
    cosim_hello_t hello;
    if (DecodeAs(data, &hello)) pids_[hello.sender] = hello.pid;
  } else if (name == channels::kReady) {
    cosim_ready_t ready;
    if (DecodeAs(data, &ready) && ready.step == current_step_)
      readies_.try_emplace(ready.sender, ready);
  } else if (name != channels::kStep && name != channels::kResend) {
    Message message{std::string(name), {}, {}};
    if (!inbox_.Watches(message.channel)) return;
    if (!DecodeHeader(data.data(), data.size(), &message.header)) return;
    message.bytes.assign(data.begin(), data.end());
    inbox_.Add(std::move(message));
  }
}

void Coordinator::PollOnce(std::chrono::microseconds timeout, int control_messages) {
  if (control_messages == 0) {
    transport_.Poll(timeout);
  } else {
    transport_.PollFor(timeout, control_messages);
  }
  if (on_poll) on_poll();
}

void Coordinator::WaitForHellos() {
  auto start = Clock::now();
  while (true) {
    auto missing = std::find_if(options_.participants.begin(), options_.participants.end(),
                                [this](const ParticipantInfo& p) { return !pids_.count(p.id); });
    if (missing == options_.participants.end()) return;
    if (Clock::now() - start > options_.startup_timeout) {
      // Name every latecomer: the first is the one whose log the user is shown.
      std::string others;
      for (auto p = std::next(missing); p != options_.participants.end(); ++p) {
        if (!pids_.count(p->id)) others += (others.empty() ? "" : ", ") + p->name;
      }
      throw RunFailure(missing->name,
                       missing->name + " did not join the bus within " +
                           Seconds(options_.startup_timeout) +
                           " (cosim.startup_timeout_s; it sent no HELLO: still starting, or hung "
                           "before its model was made" +
                           (others.empty() ? "" : "; nor did " + others) + ")");
    }
    PollOnce(std::chrono::milliseconds(10));
  }
}

void Coordinator::PublishStep(const Window& window, std::int8_t command, const Manifest& manifest) {
  cosim_step_t step;
  step.step = window.step;
  step.t_begin_ns = window.t_begin_ns;
  step.t_end_ns = window.t_end_ns;
  step.command = command;
  step.counts = manifest;
  step.n_counts = static_cast<std::int32_t>(manifest.size());
  transport_.Publish(prefix_ + std::string(channels::kStep), Encode(step));
}

void Coordinator::WaitForReadies(const Window& window, std::int8_t command,
                                 const Manifest& manifest) {
  const auto sent = Clock::now();
  step_retry_.Start(sent);
  while (readies_.size() < options_.participants.size()) {
    // Asleep until every missing READY can be in (on the shared-memory bus: one
    // wake-up per step instead of one per participant) or the retry is due.
    const auto left =
        std::chrono::ceil<std::chrono::microseconds>(step_retry_.deadline() - Clock::now());
    PollOnce(std::clamp(left, std::chrono::microseconds(0), std::chrono::microseconds(500)),
             static_cast<int>(options_.participants.size() - readies_.size()));
    auto now = Clock::now();
    if (now - sent > options_.participant_timeout) {
      for (const ParticipantInfo& p : options_.participants) {
        if (!readies_.count(p.id)) {
          throw RunFailure(p.name, p.name + " did not finish step " + std::to_string(window.step) +
                                       " within " + Seconds(options_.participant_timeout));
        }
      }
    }
    if (step_retry_.Due(now)) PublishStep(window, command, manifest);
  }
  step_retry_.Answered(Clock::now());
}

void Coordinator::WaitForData(std::int64_t step, const Manifest& manifest) {
  ResendWait wait;
  wait.missing = [&] { return inbox_.MissingFor(step, manifest); };
  wait.poll = [this](std::chrono::microseconds timeout) { PollOnce(timeout, 0); };
  wait.give_up = [&](const Missing& missing) {
    const std::string& who = NameOf(missing.sender);
    throw RunFailure(who, who + " did not resend its " + missing.channel + " messages of step " +
                              std::to_string(step));
  };
  wait.patience = options_.participant_timeout;
  resend_requests_ += RecoverMissing(transport_, prefix_, 0, step, resend_retry_, wait);
}

void Coordinator::Pace(std::int64_t t_ns, Clock::time_point wall_start) {
  if (options_.realtime_factor <= 0) return;
  auto due = wall_start +
             std::chrono::nanoseconds(static_cast<std::int64_t>(t_ns / options_.realtime_factor));
  while (Clock::now() < due) {
    auto left = std::chrono::duration_cast<std::chrono::microseconds>(due - Clock::now());
    PollOnce(std::min(left, std::chrono::microseconds(50'000)));
  }
}

RunResult Coordinator::Run() {
  WaitForHellos();
  RunResult result;
  const std::int64_t last_step =
      std::max<std::int64_t>(1, (options_.end_ns + options_.step_ns - 1) / options_.step_ns) - 1;
  auto wall_start = Clock::now();
  Manifest previous;
  bool finish_now = false;
  for (std::int64_t k = 0;; ++k) {
    Window window{k, k * options_.step_ns, (k + 1) * options_.step_ns,
                  k == last_step || finish_now};
    std::int8_t command = window.final ? cosim_step_t::FINISH : cosim_step_t::RUN;
    Pace(window.t_begin_ns, wall_start);
    current_step_ = k;
    readies_.clear();
    PublishStep(window, command, previous);
    WaitForReadies(window, command, previous);

    Manifest manifest;
    bool all_finishers_done = true;
    bool any_finisher = false;
    for (const auto& [id, ready] : readies_) {
      for (std::int32_t i = 0; i < ready.n_channels; ++i) {
        manifest.push_back(cosim_count_t{id, ready.channels[i], ready.counts[i]});
      }
      busy_ns_[id] += ready.busy_ns;
    }
    for (const ParticipantInfo& p : options_.participants) {
      if (!p.finisher) continue;
      any_finisher = true;
      all_finishers_done = all_finishers_done && readies_.at(p.id).done;
    }
    WaitForData(k, manifest);
    Inputs inputs = inbox_.Take(k);
    if (on_step) on_step(window, inputs);
    result.steps = k + 1;
    result.sim_end_ns = window.t_end_ns;
    if (window.final) {
      result.busy_ns = busy_ns_;
      result.ended_early = k < last_step;
      return result;
    }
    finish_now = options_.end_when_done && any_finisher && all_finishers_done;
    previous = std::move(manifest);
  }
}

void Coordinator::Stop(const std::function<bool()>& finished, std::chrono::milliseconds timeout) {
  auto until = Clock::now() + timeout;
  cosim_step_t stop;
  stop.step = current_step_ + 1;
  stop.t_begin_ns = stop.t_end_ns = 0;
  stop.command = cosim_step_t::STOP;
  stop.n_counts = 0;
  std::vector<std::uint8_t> bytes = Encode(stop);
  do {
    transport_.Publish(prefix_ + std::string(channels::kStep), bytes);
    transport_.Poll(std::chrono::milliseconds(20));
  } while (!finished() && Clock::now() < until);
}

}  // namespace swarmsim::cosim
