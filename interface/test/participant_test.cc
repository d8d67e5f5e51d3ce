// The lockstep over the in-memory bus: inputs arrive one step late, sorted;
// loss on the bus changes nothing; a silent participant fails the run by name.
#include "swarmsim/cosim/participant.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "swarmsim/cosim/coordinator.h"
#include "swarmsim/cosim/lossy_transport.h"
#include "swarmsim/cosim/memory_transport.h"
#include "swarmsim/cosim_hello_t.hpp"
#include "swarmsim/cosim_step_t.hpp"
#include "swarmsim/metrics_t.hpp"

namespace swarmsim::cosim {
namespace {

constexpr std::int64_t kStepNs = 10'000'000;

// Publishes a few messages per step on "DATA" and folds what it receives into a digest.
class EchoModel : public Model {
 public:
  EchoModel(std::int32_t id, int per_step) : id_(id), per_step_(per_step) {}

  std::vector<std::string> Subscriptions() const override { return {"DATA"}; }

  void Step(const Window& window, const Inputs& inputs, Outbox& out) override {
    for (const Message& m : inputs.On("DATA")) {
      auto payload = m.Decode<metrics_t>();
      EXPECT_EQ(m.header.step, window.step - 1);
      EXPECT_GE(m.header.t_ns, window.t_begin_ns - kStepNs);
      digest_ = digest_ * 1000003u + std::hash<std::string>{}(payload.json) + m.header.t_ns;
      ++received_;
    }
    EXPECT_TRUE(inputs.On("DATA").empty() || window.step > 0);
    for (int i = 0; i < per_step_; ++i) {
      metrics_t msg;
      msg.name = "p" + std::to_string(id_);
      msg.json = std::string(100, static_cast<char>('a' + (window.step + i) % 26));
      out.Publish("DATA", window.t_begin_ns + (per_step_ - i) * 1000, msg);
    }
  }

  bool Done() const override { return received_ >= 600; }

  std::uint64_t digest_ = 0;
  int received_ = 0;

 private:
  std::int32_t id_;
  int per_step_;
};

struct Outcome {
  std::vector<std::uint64_t> digests;
  std::vector<int> received;
  RunResult result;
  int observed = 0;
  std::int64_t requests = 0;  // RESENDs the participants and the coordinator published
  std::int64_t dropped = 0;   // messages the lossy bus dropped, all processes
};

Outcome RunSwarm(double drop_fraction, bool end_when_done) {
  MemoryBus bus;
  const int kParticipants = 3;
  std::vector<std::unique_ptr<Transport>> transports;
  std::vector<LossyTransport*> lossy;
  std::vector<std::unique_ptr<EchoModel>> models;
  for (int i = 0; i <= kParticipants; ++i) {
    std::unique_ptr<Transport> t = bus.Connect();
    if (drop_fraction > 0) {
      auto l = std::make_unique<LossyTransport>(std::move(t), drop_fraction, 77, i);
      lossy.push_back(l.get());
      t = std::move(l);
    }
    transports.push_back(std::move(t));
  }
  std::vector<std::thread> threads;
  std::atomic<std::int64_t> requests{0};
  for (int i = 1; i <= kParticipants; ++i) {
    models.push_back(std::make_unique<EchoModel>(i, i));
    threads.emplace_back([&, i] {
      ParticipantOptions options{"p" + std::to_string(i), i, "test"};
      Participant participant(options, *transports[i]);
      participant.Run(*models[i - 1]);
      requests += participant.resend_requests();
    });
  }
  CoordinatorOptions options;
  options.run_id = "test";
  for (int i = 1; i <= kParticipants; ++i)
    options.participants.push_back({i, "p" + std::to_string(i), true});
  options.step_ns = kStepNs;
  options.end_ns = 100 * kStepNs;
  options.end_when_done = end_when_done;
  options.observe = {"DATA", "METRICS"};
  Coordinator coordinator(options, *transports[0]);
  Outcome outcome;
  coordinator.on_step = [&](const Window&, const Inputs& inputs) {
    outcome.observed += static_cast<int>(inputs.On("DATA").size());
  };
  outcome.result = coordinator.Run();
  std::atomic<bool> stopped{false};
  std::thread joiner([&] {
    for (auto& t : threads) t.join();
    stopped = true;
  });
  coordinator.Stop([&] { return stopped.load(); }, std::chrono::seconds(10));
  joiner.join();
  outcome.requests = requests + coordinator.resend_requests();
  for (const LossyTransport* l : lossy) outcome.dropped += l->dropped();
  for (auto& m : models) {
    outcome.digests.push_back(m->digest_);
    outcome.received.push_back(m->received_);
  }
  return outcome;
}

TEST(Participant, LockstepDeliversEveryMessageOneStepLate) {
  Outcome o = RunSwarm(0.0, false);
  EXPECT_EQ(o.result.steps, 100);
  EXPECT_EQ(o.result.sim_end_ns, 100 * kStepNs);
  // Each participant receives the others' messages of steps 0..98: (1+2+3 - own) * 99.
  EXPECT_EQ(o.received, (std::vector<int>{5 * 99, 4 * 99, 3 * 99}));
  EXPECT_EQ(o.observed, 6 * 100);
}

// Nor does a lost message cost more than about one request: a requester asks once for
// what it lacks and then waits for the answer (or its retry timer); it does not ask
// again each time its own request comes back to it over the bus.
TEST(Participant, LossOnTheBusChangesNothing) {
  Outcome clean = RunSwarm(0.0, false);
  Outcome lossy = RunSwarm(0.2, false);
  EXPECT_EQ(clean.digests, lossy.digests);
  EXPECT_EQ(clean.received, lossy.received);
  EXPECT_EQ(clean.observed, lossy.observed);
  // 100 steps, 4 requesters (the coordinator observes DATA), 3 publishers: fewer requests
  // than one per step for each requester and publisher (asking at every echo: ~400 000).
  ASSERT_GT(lossy.dropped, 100);
  EXPECT_LT(lossy.requests, 100 * 4 * 3) << lossy.dropped << " messages dropped";
}

TEST(Participant, RunEndsEarlyOnceEveryFinisherIsDone) {
  Outcome o = RunSwarm(0.0, true);
  // p3 is the last to reach 600 received messages (3 per step from others): after step 200 —
  // beyond the end, so p1 (5 per step, done after 120 steps) cannot end it alone.
  EXPECT_FALSE(o.result.ended_early);
  EXPECT_EQ(o.result.steps, 100);
}

// A participant hears its own RESEND: it still waits its retry interval (2 ms,
// doubling up to 100 ms) between two requests instead of asking again at each echo.
TEST(Participant, AMissingMessageIsAskedForOncePerRetryInterval) {
  MemoryBus bus;
  auto coordinator_bus = bus.Connect();
  auto participant_bus = bus.Connect();
  EchoModel model(1, 1);
  std::thread participant([&] {
    Participant p({"p1", 1, "t", std::chrono::milliseconds(400)}, *participant_bus);
    try {
      p.Run(model);
    } catch (const ParticipantError&) {  // "... never arrived", after 400 ms
    }
  });
  int resends = 0;
  coordinator_bus->SetHandler([&](std::string_view channel, std::span<const std::uint8_t>) {
    if (channel == "SWARMSIM/t/RESEND") ++resends;
  });
  for (std::int64_t k = 0; k < 2; ++k) {
    cosim_step_t step;
    step.step = k;
    step.t_begin_ns = k * kStepNs;
    step.t_end_ns = (k + 1) * kStepNs;
    step.command = cosim_step_t::RUN;
    if (k == 1) step.counts = {cosim_count_t{9, "DATA", 1}};  // a message that never comes
    step.n_counts = static_cast<std::int32_t>(step.counts.size());
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(step.getEncodedSize()));
    step.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    coordinator_bus->Publish("SWARMSIM/t/STEP", bytes);
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
  while (std::chrono::steady_clock::now() < until) coordinator_bus->Poll(std::chrono::milliseconds(10));
  EXPECT_GE(resends, 3);
  EXPECT_LE(resends, 12);  // 2 + 4 + ... + 64 ms, then every 100 ms
  participant.join();
}

TEST(Coordinator, SilentParticipantFailsTheRunByName) {
  MemoryBus bus;
  auto coordinator_bus = bus.Connect();
  auto live_bus = bus.Connect();
  auto silent_bus = bus.Connect();
  std::atomic<bool> stop_silent{false};
  EchoModel live_model(1, 1);
  std::thread live([&] {
    Participant p({"live", 1, "t", std::chrono::milliseconds(2000)}, *live_bus);
    try {
      p.Run(live_model);
    } catch (const ParticipantError&) {
    }
  });
  // "stuck" says HELLO and then never answers a STEP.
  std::thread silent([&] {
    while (!stop_silent) {
      cosim_hello_t hello;
      hello.sender = 2;
      hello.name = "stuck";
      hello.pid = 1;
      hello.version = "x";
      std::vector<std::uint8_t> bytes(static_cast<std::size_t>(hello.getEncodedSize()));
      hello.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      silent_bus->Publish("SWARMSIM/t/HELLO", bytes);
      silent_bus->Poll(std::chrono::milliseconds(20));
    }
  });
  CoordinatorOptions options;
  options.run_id = "t";
  options.participants = {{1, "live"}, {2, "stuck"}};
  options.end_ns = 1'000'000'000;
  options.participant_timeout = std::chrono::milliseconds(300);
  Coordinator coordinator(options, *coordinator_bus);
  auto start = std::chrono::steady_clock::now();
  try {
    coordinator.Run();
    ADD_FAILURE() << "the run did not fail";
  } catch (const RunFailure& failure) {
    EXPECT_EQ(failure.participant, "stuck");
    EXPECT_STREQ(failure.what(), "stuck did not finish step 0 within 0.3 s");
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  stop_silent = true;
  coordinator.Stop([] { return false; }, std::chrono::milliseconds(100));
  silent.join();
  live.join();
}

TEST(Coordinator, ParticipantsThatNeverJoinAreNamed) {
  MemoryBus bus;
  auto coordinator_bus = bus.Connect();
  CoordinatorOptions options;
  options.run_id = "t";
  options.participants = {{1, "engine"}, {2, "python"}, {3, "lead"}};
  options.end_ns = 1'000'000'000;
  options.startup_timeout = std::chrono::milliseconds(100);
  Coordinator coordinator(options, *coordinator_bus);
  try {
    coordinator.Run();
    ADD_FAILURE() << "the run did not fail";
  } catch (const RunFailure& failure) {
    EXPECT_EQ(failure.participant, "engine");
    EXPECT_STREQ(failure.what(),
                 "engine did not join the bus within 0.1 s (cosim.startup_timeout_s; it sent no "
                 "HELLO: still starting, or hung before its model was made; nor did python, lead)");
  }
  coordinator.Stop([] { return true; }, std::chrono::milliseconds(10));
}

}  // namespace
}  // namespace swarmsim::cosim
