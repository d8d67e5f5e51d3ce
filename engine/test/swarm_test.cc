// Flight behaviour of the whole engine: hover, go-to, take-off, land, step
// responses, ownership, collisions. Numbers are those of issue 3 and docs/engine.md.
#include "swarmsim/engine/swarm.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "test_util.h"

namespace swarmsim::engine {
namespace {
using namespace swarmsim::engine::testing;

TEST(SwarmHover, HoldsWithinTwentyCentimetresWithoutWind) {
  Swarm s(IdealConfig(), {Spec({0, 0, 10})}, 1);
  double max_dev = 0.0;
  Fly(s, 30.0, [&] { max_dev = std::max(max_dev, Dist(s.Truth(0).position_m, {0, 0, 10})); });
  std::printf("hover no wind: max deviation %.4f m\n", max_dev);
  EXPECT_LT(max_dev, 0.2);
}

TEST(SwarmHover, HoldsWithinOneMetreInFiveMetrePerSecondWindWithTurbulence) {
  EngineConfig c = IdealConfig();
  c.wind.mean_speed_m_s = 5.0;
  c.wind.from_direction_rad = 0.7;
  Swarm s(c, {Spec({0, 0, 10})}, 7);
  double max_dev = 0.0;
  Fly(s, 10.0);  // wind switched on at t = 0: let the integrator settle first
  Fly(s, 60.0, [&] { max_dev = std::max(max_dev, Dist(s.Truth(0).position_m, {0, 0, 10})); });
  std::printf("hover 5 m/s wind + turbulence: max deviation %.4f m\n", max_dev);
  EXPECT_LT(max_dev, 1.0);
}

TEST(SwarmGoto, HundredMetresAtTenMetresPerSecond) {
  Swarm s(IdealConfig(), {Spec({0, 0, 20})}, 1);
  Fly(s, 2.0);
  s.DrainEvents();
  ASSERT_TRUE(s.ApplyCommand("test", 0, Goto({100, 0, 20}, 10.0, 42)).accepted);
  double max_speed = 0.0;
  std::int64_t done_ns = -1;
  Fly(s, 25.0, [&] {
    max_speed = std::max(max_speed, std::hypot(s.Truth(0).velocity_m_s.x, s.Truth(0).velocity_m_s.y));
    for (const auto& e : s.DrainEvents())
      if (e.type == EventType::kCommandCompleted && e.command_id == 42) done_ns = e.t_ns;
  });
  const double err = Dist(s.Truth(0).position_m, {100, 0, 20});
  std::printf("goto 100 m @ 10 m/s: final error %.4f m, max speed %.4f m/s (overshoot %.2f %%), done at %.2f s\n",
              err, max_speed, 100.0 * (max_speed - 10.0) / 10.0, done_ns * 1e-9);
  EXPECT_GT(done_ns, 0);
  EXPECT_LT(err, 0.5);
  EXPECT_LT(max_speed, 10.5);
  EXPECT_GT(max_speed, 9.5);  // it did reach cruise speed
}

}  // namespace
}  // namespace swarmsim::engine
