#include "swarmsim/cosim/participant.h"

#include <unistd.h>

#include <algorithm>

#include "resend.h"
#include "swarmsim/cosim_hello_t.hpp"
#include "swarmsim/cosim_ready_t.hpp"
#include "swarmsim/interface/channels.h"
#include "swarmsim/interface/version.h"
#include "swarmsim/metrics_t.hpp"

namespace swarmsim::cosim {

using Clock = std::chrono::steady_clock;

Participant::Participant(ParticipantOptions options, Transport& transport)
    : options_(std::move(options)),
      transport_(transport),
      prefix_(channels::Prefix(options_.run_id)),
      inbox_(options_.id),
      outbox_(transport, options_.run_id, options_.id),
      resend_retry_(options_.retry_interval, kLongestResendRetry) {
  transport_.SetHandler([this](std::string_view channel, std::span<const std::uint8_t> data) {
    OnMessage(channel, data);
  });
}

void Participant::OnMessage(std::string_view channel, std::span<const std::uint8_t> data) {
  if (!channel.starts_with(prefix_)) return;
  std::string_view name = channel.substr(prefix_.size());
  if (name == channels::kStep) {
    cosim_step_t step;
    if (!DecodeAs(data, &step)) return;
    last_heard_ = Clock::now();
    for (const cosim_step_t& queued : steps_) {
      if (queued.step == step.step && queued.command == step.command) return;  // a retry
    }
    steps_.push_back(std::move(step));
  } else if (name == channels::kResend) {
    cosim_resend_t request;
    if (!DecodeAs(data, &request) || request.sender != options_.id) return;
    outbox_.Resend(request.step, request.channel, request.seqs);
  } else if (name != channels::kHello && name != channels::kReady) {
    Message message{std::string(name), {}, {}};
    if (!DecodeHeader(data.data(), data.size(), &message.header)) return;
    if (!inbox_.Watches(message.channel)) return;
    message.bytes.assign(data.begin(), data.end());
    inbox_.Add(std::move(message));
  }
}

void Participant::Run(Model& model) {
  transport_.Subscribe(prefix_ + std::string(channels::kStep));
  transport_.Subscribe(prefix_ + std::string(channels::kResend));
  for (const std::string& channel : model.Subscriptions()) {
    inbox_.Watch(channel);
    transport_.Subscribe(prefix_ + channel);
  }
  last_heard_ = Clock::now();
  bool started = false;
  auto next_hello = Clock::now();
  while (!stop_) {
    if (!started && Clock::now() >= next_hello) {
      PublishHello();
      next_hello = Clock::now() + std::chrono::milliseconds(200);
    }
    // Asleep until a control message (STEP, RESEND) comes: data of the step the others
    // are in is read when STEP asks for it.
    transport_.PollFor(std::chrono::milliseconds(50), 1);
    while (!steps_.empty() && !stop_) {
      cosim_step_t step = std::move(steps_.front());
      steps_.erase(steps_.begin());
      started = true;
      if (step.command == cosim_step_t::STOP) {
        stop_ = true;
      } else if (step.step == completed_ && !last_ready_.empty()) {
        transport_.Publish(prefix_ + std::string(channels::kReady), last_ready_);
      } else if (step.step == completed_ + 1) {
        GatherInputs(step);
        Advance(model, step);
      } else if (step.step > completed_ + 1) {
        throw ParticipantError(options_.name + ": STEP " + std::to_string(step.step) +
                               " arrived before step " + std::to_string(completed_ + 1) +
                               " was done (two coordinators on one run id?)");
      }
    }
    if (Clock::now() - last_heard_ > options_.coordinator_timeout) {
      throw ParticipantError(options_.name + ": the coordinator has been silent for " +
                             std::to_string(options_.coordinator_timeout.count() / 1000.0) + " s");
    }
  }
}

void Participant::GatherInputs(const cosim_step_t& step) {
  if (step.step == 0) return;
  transport_.Poll(std::chrono::microseconds(0));
  ResendWait wait;
  wait.missing = [&] { return inbox_.MissingFor(step.step - 1, step.counts); };
  wait.poll = [this](std::chrono::microseconds timeout) { transport_.Poll(timeout); };
  wait.give_up = [&](const Missing& missing) {
    throw ParticipantError(options_.name + ": messages of participant " +
                           std::to_string(missing.sender) + " on " + missing.channel + " in step " +
                           std::to_string(step.step - 1) + " never arrived");
  };
  wait.patience = options_.coordinator_timeout;
  resend_requests_ +=
      RecoverMissing(transport_, prefix_, options_.id, step.step - 1, resend_retry_, wait);
}

void Participant::Advance(Model& model, const cosim_step_t& step) {
  Window window{step.step, step.t_begin_ns, step.t_end_ns, step.command == cosim_step_t::FINISH};
  Inputs inputs = inbox_.Take(step.step - 1);
  auto busy_start = Clock::now();
  outbox_.BeginStep(step.step);
  model.Step(window, inputs, outbox_);
  if (window.final) {
    metrics_t metrics;
    metrics.name = options_.name;
    metrics.json = model.Metrics().dump();
    outbox_.Publish(channels::kMetrics, window.t_end_ns, metrics);
  }
  cosim_ready_t ready;
  ready.sender = options_.id;
  ready.step = step.step;
  ready.done = model.Done();
  ready.busy_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - busy_start).count();
  for (const auto& [channel, count] : outbox_.counts()) {
    ready.channels.push_back(channel);
    ready.counts.push_back(count);
  }
  ready.n_channels = static_cast<std::int32_t>(ready.channels.size());
  last_ready_ = Encode(ready);
  completed_ = step.step;
  PublishReady();
}

void Participant::PublishReady() {
  transport_.Publish(prefix_ + std::string(channels::kReady), last_ready_);
}

void Participant::PublishHello() {
  cosim_hello_t hello;
  hello.sender = options_.id;
  hello.name = options_.name;
  hello.pid = ::getpid();
  hello.version = kVersion;
  transport_.Publish(prefix_ + std::string(channels::kHello), Encode(hello));
}

}  // namespace swarmsim::cosim
