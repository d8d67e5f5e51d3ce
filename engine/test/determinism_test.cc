// Bitwise determinism: 60 s of flight with wind, turbulence and GNSS noise
// gives identical states and events on every run; the seed matters; the cut
// of the time line into exchange steps does not.
#include <gtest/gtest.h>

#include <cstring>

#include "swarmsim/engine/swarm.h"
#include "test_util.h"

namespace swarmsim::engine {
namespace {
using namespace swarmsim::engine::testing;

// FNV-1a over raw bytes.
struct Hash {
  std::uint64_t h = 1469598103934665603ULL;
  void Bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ULL;
  }
  void Double(double v) { Bytes(&v, sizeof v); }
  void Vec(const Vec3& v) {
    Double(v.x());
    Double(v.y());
    Double(v.z());
  }
  void State(const UavState& s) {
    Bytes(&s.t_ns, sizeof s.t_ns);
    Vec(s.position_m);
    Vec(s.velocity_m_s);
    Double(s.attitude.w());
    Double(s.attitude.x());
    Double(s.attitude.y());
    Double(s.attitude.z());
    Vec(s.angular_rate_rad_s);
    Double(s.battery_voltage_v);
    Double(s.energy_used_wh);
  }
};

std::uint64_t RunScenario(std::uint64_t seed, std::int64_t exchange_ns) {
  EngineConfig c;  // default GNSS noise
  c.wind.mean_speed_m_s = 6.0;
  c.wind.from_direction_rad = 1.2;
  std::vector<UavSpec> specs;
  for (int i = 0; i < 6; ++i) specs.push_back(Spec({8.0 * i, 0, 0}));
  Swarm s(c, specs, seed);
  Hash h;
  for (int i = 0; i < 6; ++i) {
    s.ApplyCommand("test", i, Cmd(CommandType::kArm, 1));
    Command to = Cmd(CommandType::kTakeoff, 2);
    to.altitude_m = 10 + i;
    s.ApplyCommand("test", i, to);
  }
  const std::int64_t end = 60 * kNsPerS;
  bool sent = false;
  std::vector<Event> events;
  for (std::int64_t t = exchange_ns; t <= end; t += exchange_ns) {
    if (!sent &&
        t - exchange_ns >= 20 * kNsPerS) {  // window start 20 s: TimeNs() == 20 s for both cuts
      for (int i = 0; i < 6; ++i) s.ApplyCommand("test", i, Goto({8.0 * i + 60, 40, 15}, 8.0, 3));
      sent = true;
    }
    s.Step(t);
    if (t % (20 * 1'000'000) == 0)  // sample every 20 ms (common to both step sizes)
      for (int i = 0; i < 6; ++i) {
        h.State(s.Truth(i));
        h.State(s.Estimate(i));
      }
    for (Event& e : s.DrainEvents()) events.push_back(std::move(e));
  }
  // Events are hashed apart from states: how often they are drained must not matter.
  Hash he;
  for (const Event& e : events) {
    he.Bytes(&e.t_ns, sizeof e.t_ns);
    he.Bytes(&e.type, sizeof e.type);
    he.Bytes(&e.uav, sizeof e.uav);
    he.Double(e.speed_m_s);
    he.Bytes(e.detail.data(), e.detail.size());
  }
  h.Bytes(&he.h, sizeof he.h);
  EXPECT_GT(events.size(), 30u);
  for (int i = 0; i < 6; ++i) {
    h.Double(s.Metrics(i).distance_flown_m);
    h.Double(s.Metrics(i).energy_wh);
  }
  return h.h;
}

TEST(Determinism, SixtySecondsWithWindAndGnssNoiseAreBitwiseIdentical) {
  const std::uint64_t a = RunScenario(2024, 10'000'000);
  const std::uint64_t b = RunScenario(2024, 10'000'000);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, RunScenario(2025, 10'000'000));  // the seed reaches the noise
}

TEST(Determinism, ExchangeStepDoesNotChangeResults) {
  // Commands are applied at the same TimeNs() in both runs, so only the cut differs.
  EXPECT_EQ(RunScenario(7, 10'000'000), RunScenario(7, 20'000'000));
}

}  // namespace
}  // namespace swarmsim::engine
