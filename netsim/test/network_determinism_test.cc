// Bitwise determinism and culling invariance.
#include <gtest/gtest.h>

#include <bit>
#include <sstream>

#include "swarmsim/core/random.h"
#include "swarmsim/netsim/network.h"
#include "test_util.h"

namespace swarmsim::netsim {
namespace {

struct Outcome {
  std::vector<Delivery> deliveries;
  std::string csv;
};

// 80 UAVs scattered over 1.6 km x 1.6 km at 10..60 m, a few buildings,
// everybody broadcasting 100 B at 10 Hz for 4 s, positions moving every
// 10 ms window.
Outcome Scenario(ChannelConfig c, std::uint64_t seed, double extent_m = 1600) {
  const int n = 80;
  RandomStream layout(1234);
  std::vector<Vec3> pos(n), vel(n);
  for (int i = 0; i < n; ++i) {
    pos[i] =
        Vec3{extent_m * layout.Uniform(), extent_m * layout.Uniform(), 10 + 50 * layout.Uniform()};
    vel[i] = Vec3{10 * layout.Uniform() - 5, 10 * layout.Uniform() - 5, 0};
  }
  std::vector<Building> city;
  for (int i = 0; i < 30; ++i) {
    const double x = extent_m * layout.Uniform(), y = extent_m * layout.Uniform();
    city.push_back(Building{
        {{x, y}, {x + 30, y}, {x + 30, y + 20}, {x, y + 20}}, 0.0, 15 + 30 * layout.Uniform()});
  }
  Network net(c, n, seed, Buildings(city));
  std::vector<testing::Tx> txs;
  for (int i = 0; i < n; ++i) {
    testing::Periodic(txs, i, static_cast<TimeNs>(layout.UniformInt(100'000'000)), 100 * kNsPerMs,
                      40);
  }
  std::stable_sort(txs.begin(), txs.end(),
                   [](const auto& a, const auto& b) { return a.t_ns < b.t_ns; });
  Outcome run;
  std::size_t k = 0;
  const TimeNs dt = 10 * kNsPerMs;
  for (TimeNs t = 0; t < 4 * kNsPerS; t += dt) {
    net.SetPositions(t, pos);
    for (int i = 0; i < n; ++i) {
      pos[i].x() += vel[i].x() * 0.01;
      pos[i].y() += vel[i].y() * 0.01;
    }
    while (k < txs.size() && txs[k].t_ns < t + dt) {
      net.Transmit(txs[k].t_ns, txs[k].node,
                   std::vector<std::uint8_t>(100, static_cast<std::uint8_t>(k)));
      ++k;
    }
    net.AdvanceTo(t + dt, run.deliveries);
  }
  std::ostringstream csv;
  WriteStatisticsCsv(csv, net.GetStatistics());
  run.csv = csv.str();
  return run;
}

// Number of deliveries that differ in any field, bitwise.
std::size_t Differences(const Outcome& a, const Outcome& b) {
  std::size_t diff = a.deliveries.size() > b.deliveries.size()
                         ? a.deliveries.size() - b.deliveries.size()
                         : b.deliveries.size() - a.deliveries.size();
  for (std::size_t i = 0; i < std::min(a.deliveries.size(), b.deliveries.size()); ++i) {
    const Delivery &x = a.deliveries[i], &y = b.deliveries[i];
    if (x.receiver != y.receiver || x.sender != y.sender || x.t_rx_ns != y.t_rx_ns ||
        x.seq != y.seq || *x.payload != *y.payload ||
        std::bit_cast<std::uint64_t>(x.rx_power_dbm) !=
            std::bit_cast<std::uint64_t>(y.rx_power_dbm) ||
        std::bit_cast<std::uint64_t>(x.sinr_db) != std::bit_cast<std::uint64_t>(y.sinr_db))
      ++diff;
  }
  return diff;
}

ChannelConfig Fading() {
  ChannelConfig c = testing::DcfConfig();
  c.propagation.shadowing_sigma_db = 4.0;
  c.propagation.nakagami = true;
  return c;
}

TEST(Determinism, SameSeedTwiceIsBitIdentical) {
  // Dense (300 m square): contention, backoff, collisions and fading all play.
  const Outcome a = Scenario(Fading(), 5, 300), b = Scenario(Fading(), 5, 300);
  std::printf("  deliveries %zu\n", a.deliveries.size());
  EXPECT_GT(a.deliveries.size(), 20000u);
  EXPECT_EQ(Differences(a, b), 0u);
  EXPECT_EQ(a.csv, b.csv);
  const Outcome other = Scenario(Fading(), 6, 300);
  EXPECT_NE(Differences(a, other), 0u);  // the seed matters
}

// 79 receivers per sender: above the size from which the channel splits a
// frame's receivers over its threads.
TEST(Threads, OneTwoAndThreeThreadsAreBitIdentical) {
  ChannelConfig c = Fading();
  const Outcome one = Scenario(c, 5, 300);
  c.threads = 2;
  const Outcome two = Scenario(c, 5, 300);
  c.threads = 3;
  const Outcome three = Scenario(c, 5, 300);
  std::printf("  deliveries %zu\n", one.deliveries.size());
  EXPECT_GT(one.deliveries.size(), 20000u);
  EXPECT_EQ(Differences(one, two), 0u);
  EXPECT_EQ(Differences(one, three), 0u);
  EXPECT_EQ(one.csv, two.csv);
  EXPECT_EQ(one.csv, three.csv);
}

TEST(Culling, OnAndOffAreBitIdenticalWithoutFading) {
  ChannelConfig on = testing::DcfConfig(), off = on;
  off.culling.enabled = false;
  const Outcome a = Scenario(on, 9), b = Scenario(off, 9);
  std::printf("  deliveries %zu\n", a.deliveries.size());
  EXPECT_GT(a.deliveries.size(), 1000u);
  EXPECT_EQ(Differences(a, b), 0u);
  EXPECT_EQ(a.csv, b.csv);
}

TEST(Culling, MarginIsConservativeWithShadowingAndFading) {
  ChannelConfig on = Fading(), off = on;
  off.culling.enabled = false;
  const Outcome a = Scenario(on, 9), b = Scenario(off, 9);
  std::printf("  deliveries on %zu off %zu, differing %zu\n", a.deliveries.size(),
              b.deliveries.size(), Differences(a, b));
  EXPECT_EQ(Differences(a, b), 0u);
  EXPECT_EQ(a.csv, b.csv);
  // Without a margin the culling is not conservative and results change.
  on.culling.shadowing_sigmas = 0;
  on.culling.fading_margin_db = 0;
  EXPECT_NE(Differences(Scenario(on, 9), b), 0u);
}

}  // namespace
}  // namespace swarmsim::netsim
