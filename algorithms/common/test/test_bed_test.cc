// The test bed runs agents, the engine and the channel in one process, in the real
// lockstep: the swarm moves as the agents command it, radio packets arrive, events
// and metrics come back, and two runs of one scenario are byte-for-byte the same.
#include "swarmsim/agent/test_bed.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "swarmsim/agent/commands.h"
#include "swarmsim/core/params.h"
#include "swarmsim/uav_state_t.hpp"

namespace swarmsim::agent {
namespace {

struct ClimbParams {
  double altitude_m = 12;  // climb to this altitude [m]
};

const params::Table<ClimbParams>& ClimbTable() {
  static const auto table = params::Table<ClimbParams>().Number(
      "altitude_m", &ClimbParams::altitude_m, 1, 100, "altitude to climb to [m]");
  return table;
}

// Takes off, says so once at altitude, broadcasts its id every 100 ms, counts what it hears.
class ClimbAgent : public Agent {
 public:
  explicit ClimbAgent(double altitude_m) : altitude_m_(altitude_m) {}
  void Step(const Tick& tick, Actions& act) override {
    heard_ += static_cast<int>(tick.received.size());
    if (tick.own.t_ns < 0 || !tick.own.owned) return;
    if (!started_) {
      started_ = true;
      uav_command_t takeoff = SimpleCommand(uav_command_t::TAKEOFF);
      takeoff.altitude_m = altitude_m_;
      act.Command(tick.t_begin_ns, SimpleCommand(uav_command_t::ARM));
      act.Command(tick.t_begin_ns, takeoff);
    } else if (!up_ && tick.own.mode == uav_state_t::MODE_HOLD) {
      up_ = true;
      act.Event(tick.t_begin_ns, "climbed", {{"z_m", tick.own.position_m[2]}});
    }
    if (tick.t_begin_ns % (100 * kNsPerMs) == 0)
      act.Send(tick.t_begin_ns + tick.own.id * kNsPerMs, {static_cast<std::uint8_t>(tick.own.id)});
  }
  bool Done() const override { return up_; }
  nlohmann::json Metrics() const override { return {{"heard", heard_}}; }

 private:
  double altitude_m_;
  bool started_ = false, up_ = false;
  int heard_ = 0;
};

const scenario::ModuleDescriptor& ClimbDescriptor() {
  static const scenario::ModuleDescriptor d{
      .name = "climb",
      .doc = "test module",
      .program = "none",
      .params = ClimbTable().schema(),
  };
  return d;
}

std::unique_ptr<AgentHost> MakeClimbHost(const cosim::ParticipantContext& context) {
  const ClimbParams p = ClimbTable().Bind(context.module_params());
  std::vector<std::unique_ptr<Agent>> agents;
  agents.reserve(static_cast<std::size_t>(context.scenario.uav_count()));
  for (int i = 0; i < context.scenario.uav_count(); ++i)
    agents.push_back(std::make_unique<ClimbAgent>(p.altitude_m));
  return std::make_unique<AgentHost>(context.options.name, std::move(agents));
}

constexpr const char* kScenario = R"(
seed: 3
duration_s: 30
uavs: {count: 4, layout: grid, spacing_m: 10}
modules:
  - module: climb
    params: {altitude_m: 12}
)";

TEST(TestBed, AgentsFlyTheEngineSwarmAndHearEachOther) {
  TestBed bed({{&ClimbDescriptor(), MakeClimbHost}});
  const TestBedRun run = bed.Run(kScenario);
  EXPECT_TRUE(run.result.ended_early);  // every agent done before 30 s
  ASSERT_EQ(run.states.size(), static_cast<std::size_t>(run.result.steps));
  EXPECT_EQ(run.Events("climbed").size(), 4u);
  for (const uav_state_t& u : run.states.back().uavs) EXPECT_NEAR(u.truth.position_m[2], 12.0, 0.5);
  for (const auto& a : run.Metrics("climb")["agents"]) EXPECT_GT(a["heard"].get<int>(), 0);
  EXPECT_TRUE(run.Metrics("engine").is_object());
  EXPECT_TRUE(run.Metrics("netsim").is_object());
}

TEST(TestBed, RunsAreByteForByteTheSame) {
  TestBed bed({{&ClimbDescriptor(), MakeClimbHost}});
  const TestBedRun a = bed.Run(kScenario), b = bed.Run(kScenario);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t k = 0; k < a.states.size(); ++k) {
    std::vector<std::uint8_t> x(static_cast<std::size_t>(a.states[k].getEncodedSize()));
    std::vector<std::uint8_t> y(static_cast<std::size_t>(b.states[k].getEncodedSize()));
    a.states[k].encode(x.data(), 0, static_cast<int>(x.size()));
    b.states[k].encode(y.data(), 0, static_cast<int>(y.size()));
    ASSERT_EQ(x, y) << "step " << k;
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].t_ns, b.events[i].t_ns);
    EXPECT_EQ(a.events[i].kind, b.events[i].kind);
    EXPECT_EQ(a.events[i].detail, b.events[i].detail);
  }
  EXPECT_EQ(a.metrics, b.metrics);
}

TEST(TestBed, InvalidScenarioIsReportedByLine) {
  TestBed bed({{&ClimbDescriptor(), MakeClimbHost}});
  EXPECT_THAT(
      [&] {
        bed.Resolve("duration_s: 5\nmodules:\n  - module: climb\n    params: {altitude_m: 500}\n");
      },
      testing::ThrowsMessage<scenario::ScenarioError>(testing::StrEq(
          "test_bed.yaml:4: modules[0].params.altitude_m: 500 is out of range [1, 100]")));
}

}  // namespace
}  // namespace swarmsim::agent
