// The agent host's handling of bus commands (SWARM_COMMAND), without processes: the
// commands to its module reach every agent in the same tick; others are logged; the
// commands its agents send are checked, published inside the window and logged. Its
// metrics: the agents', completed by the module's summary.
#include "swarmsim/agent/agent_host.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "swarmsim/cosim/inbox.h"
#include "swarmsim/cosim/outbox.h"
#include "swarmsim/cosim/transport.h"
#include "swarmsim/interface/channels.h"
#include "swarmsim/sim_event_batch_t.hpp"
#include "swarmsim/swarm_command_t.hpp"

namespace swarmsim::agent {
namespace {

// Keeps what the host publishes.
class RecordingTransport : public cosim::Transport {
 public:
  void Publish(std::string_view channel, std::span<const std::uint8_t> data) override {
    sent.emplace_back(std::string(channel), std::vector<std::uint8_t>(data.begin(), data.end()));
  }
  void SetHandler(Handler) override {}
  void Subscribe(const std::string&) override {}
  int Poll(std::chrono::microseconds) override { return 0; }

  // Message `i` decoded as LCM type `Lcm`; a message that does not decode fails the test.
  template <class Lcm>
  Lcm Decoded(std::size_t i) const {
    const std::vector<std::uint8_t>& bytes = sent.at(i).second;
    Lcm message;
    EXPECT_GE(message.decode(bytes.data(), 0, static_cast<int>(bytes.size())), 0)
        << "message " << i;
    return message;
  }

  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> sent;
};

// Remembers the commands of every tick.
class CommandRecorder : public Agent {
 public:
  void Step(const Tick& tick, Actions&) override {
    for (const BusCommand& c : tick.commands) seen.push_back(c);
  }
  bool Done() const override { return false; }
  std::vector<BusCommand> seen;
};

cosim::Message CommandMessage(std::int32_t seq, std::int64_t t_ns, const std::string& module,
                              const std::string& command, const std::string& params = "{}") {
  swarm_command_t c;
  c.header.t_ns = t_ns;
  c.header.sender = 7;
  c.header.step = 4;
  c.header.seq = seq;
  c.module = module;
  c.command = command;
  c.params = params;
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(c.getEncodedSize()));
  c.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return {std::string(channels::kSwarmCommand), c.header, std::move(bytes)};
}

TEST(AgentHost, BusCommandsToTheModuleReachEveryAgentInTheSameTickOthersAreLogged) {
  std::vector<std::unique_ptr<Agent>> agents;
  std::vector<CommandRecorder*> recorders;
  for (int i = 0; i < 3; ++i) {
    auto a = std::make_unique<CommandRecorder>();
    recorders.push_back(a.get());
    agents.push_back(std::move(a));
  }
  AgentHost host("muscop", std::move(agents), false, {"reconfigure"});
  const auto subscriptions = host.Subscriptions();
  EXPECT_NE(
      std::find(subscriptions.begin(), subscriptions.end(), std::string(channels::kSwarmCommand)),
      subscriptions.end());

  cosim::Inbox inbox(2);
  inbox.Watch(std::string(channels::kSwarmCommand));
  ASSERT_TRUE(
      inbox.Add(CommandMessage(0, 45'000'000, "muscop", "reconfigure", R"({"why":"test"})")));
  ASSERT_TRUE(inbox.Add(CommandMessage(1, 45'000'000, "muscop", "dance")));
  ASSERT_TRUE(
      inbox.Add(CommandMessage(2, 45'000'000, "reconfig", "reconfigure")));  // another module's
  const cosim::Inputs inputs = inbox.Take(4);
  RecordingTransport transport;
  cosim::Outbox out(transport, "run", 2);
  out.BeginStep(5);
  host.Step({5, 50'000'000, 60'000'000, false}, inputs, out);

  for (const CommandRecorder* r : recorders) {
    ASSERT_EQ(r->seen.size(), 1u);
    EXPECT_EQ(r->seen[0].t_ns, 45'000'000);
    EXPECT_EQ(r->seen[0].command, "reconfigure");
    EXPECT_EQ(r->seen[0].params["why"], "test");
  }
  ASSERT_EQ(transport.sent.size(), 1u);
  EXPECT_EQ(transport.sent[0].first, "SWARMSIM/run/EVENTS");
  const auto events = transport.Decoded<sim_event_batch_t>(0);
  ASSERT_EQ(events.events.size(), 2u);
  EXPECT_EQ(events.events[0].kind, "command_received");
  EXPECT_EQ(events.events[0].uav, -1);
  EXPECT_EQ(events.events[0].t_ns, 50'000'000);
  EXPECT_EQ(events.events[1].kind, "command_rejected");
  const auto rejected = nlohmann::json::parse(events.events[1].detail);
  EXPECT_EQ(rejected["reason"], "module 'muscop' takes no command 'dance'");
  EXPECT_EQ(rejected["allowed"], nlohmann::json::array({"reconfigure"}));
}

// Sends one command, 5 ns before its window starts.
class Station : public Agent {
 public:
  explicit Station(std::string to) : to_(std::move(to)) {}
  void Step(const Tick& tick, Actions& act) override {
    act.SendCommand(tick.t_begin_ns - 5, to_, "reconfigure", {{"speed", 2}});
  }
  bool Done() const override { return true; }

 private:
  std::string to_;
};

std::vector<std::unique_ptr<Agent>> OneStation(const std::string& to) {
  std::vector<std::unique_ptr<Agent>> agents;
  agents.push_back(std::make_unique<Station>(to));
  return agents;
}

TEST(AgentHost, SentCommandsArePublishedInsideTheWindowAndLogged) {
  AgentHost host("station", OneStation("reconfig"));
  RecordingTransport transport;
  cosim::Outbox out(transport, "run", 6);
  out.BeginStep(100);
  host.Step({100, 1'000'000'000, 1'010'000'000, false}, cosim::Inputs(), out);
  ASSERT_EQ(transport.sent.size(), 2u);
  EXPECT_EQ(transport.sent[0].first, "SWARMSIM/run/SWARM_COMMAND");
  EXPECT_EQ(transport.sent[1].first, "SWARMSIM/run/EVENTS");
  const auto c = transport.Decoded<swarm_command_t>(0);
  EXPECT_EQ(c.header.t_ns, 1'000'000'000);  // clamped into the window
  EXPECT_EQ(c.module, "reconfig");
  EXPECT_EQ(c.command, "reconfigure");
  EXPECT_EQ(c.params, R"({"speed":2})");
  const auto events = transport.Decoded<sim_event_batch_t>(1);
  ASSERT_EQ(events.events.size(), 1u);
  EXPECT_EQ(events.events[0].kind, "command_sent");
  EXPECT_EQ(events.events[0].uav, -1);
  EXPECT_EQ(events.events[0].t_ns, 1'000'000'000);
  EXPECT_EQ(nlohmann::json::parse(events.events[0].detail),
            (nlohmann::json{
                {"module", "reconfig"}, {"command", "reconfigure"}, {"params", {{"speed", 2}}}}));
}

TEST(AgentHost, ARefusedCommandFailsTheStepWithTheReason) {
  AgentHost host("station", OneStation("timed"));
  host.CheckCommandsWith([](const std::string& module, const std::string& command) {
    return module == "timed" ? "module '" + module + "' cannot take '" + command + "'"
                             : std::string();
  });
  RecordingTransport transport;
  cosim::Outbox out(transport, "run", 6);
  out.BeginStep(0);
  EXPECT_THAT(
      [&] {
        host.Step({0, 0, 10'000'000, false}, cosim::Inputs(), out);
      },
      testing::ThrowsMessage<std::invalid_argument>(
          testing::StrEq("module_command: module 'timed' cannot take 'reconfigure'")));
  EXPECT_TRUE(transport.sent.empty());
}

TEST(AgentHost, TheSummaryAddsModuleWideFiguresToThePerAgentMetrics) {
  AgentHost host("station", OneStation("reconfig"));
  const nlohmann::json agents = nlohmann::json::array({nlohmann::json::object()});
  EXPECT_EQ(host.Metrics(), (nlohmann::json{{"agents", agents}}));
  host.SummariseWith(
      [](nlohmann::json& metrics) { metrics["agents_done"] = metrics["agents"].size(); });
  EXPECT_EQ(host.Metrics(), (nlohmann::json{{"agents", agents}, {"agents_done", 1}}));
}

}  // namespace
}  // namespace swarmsim::agent
