// ideal, range and ardusim_80211a.
#include <gtest/gtest.h>

#include <cmath>

#include "swarmsim/netsim/network.h"
#include "test_util.h"

namespace swarmsim::netsim {
namespace {

using testing::Count;
using testing::Drive;
using testing::Periodic;
using testing::Tx;

TEST(Ideal, EveryPacketToEveryOtherNodeAfterTheLatency) {
  ChannelConfig c;
  c.model = ChannelModel::kIdeal;
  Network net(c, 4, 1);
  net.SetPositions(0, std::vector<Vec3>{{0, 0, 0}, {1e5, 0, 0}, {0, 1e6, 0}, {5, 5, 5}});
  net.Transmit(1234, 2, {1, 2, 3});
  const auto ds = net.AdvanceTo(10 * kNsPerMs);
  ASSERT_EQ(ds.size(), 3u);
  for (const Delivery& d : ds) {
    EXPECT_EQ(d.sender, 2);
    EXPECT_EQ(d.t_rx_ns, 1234 + kNsPerMs);
    EXPECT_EQ(d.payload->size(), 3u);
  }
  EXPECT_EQ(ds[0].receiver, 0);  // ordered by receiver at equal times
  EXPECT_EQ(ds[2].receiver, 3);
}

TEST(Range, DeliversWithinTheRangeOnly) {
  ChannelConfig c;
  c.model = ChannelModel::kRange;
  Network net(c, 3, 1);
  net.SetPositions(0, std::vector<Vec3>{{0, 0, 0}, {799.9, 0, 0}, {0, 0, 800.1}});
  net.Transmit(0, 0, {0});
  const auto ds = net.AdvanceTo(10 * kNsPerMs);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].receiver, 1);
  EXPECT_EQ(net.GetStatistics().nodes[2].rx.lost_range, 1u);
}

TEST(Ardusim, LossAtHundredFiveHundredThousandMetresMatchesThePolynomial) {
  ChannelConfig c;
  c.model = ChannelModel::kArdusim80211a;
  const double ds_m[] = {100, 500, 1000, 1400};
  Network net(c, 5, 77);
  std::vector<Vec3> pos = {{0, 0, 20}};
  for (int i = 0; i < 4; ++i) {
    const double a = M_PI / 2 * i;
    pos.push_back(Vec3{ds_m[i] * std::cos(a), ds_m[i] * std::sin(a), 20});
  }
  net.SetPositions(0, pos);
  const int n = 40000;
  std::vector<Tx> txs;
  Periodic(txs, 0, kNsPerMs, 10 * kNsPerMs, n, 80);
  const auto ds = Drive(net, txs, n * 10 * kNsPerMs + kNsPerMs);
  for (int i = 0; i < 4; ++i) {
    const double d = ds_m[i];
    const double expected = std::min(1.0, 5.335e-7 * d * d + 3.395e-5 * d);
    const double measured = 1.0 - static_cast<double>(Count(ds, 0, 1 + i)) / n;
    std::printf("  d %.0f m  polynomial loss %.4f  measured %.4f\n", d, expected, measured);
    EXPECT_NEAR(measured, expected, 0.01);
  }
  // Airtime of 80 B: 20 + 4 * ceil(141/3) = 208 us.
  EXPECT_EQ(ds[0].t_rx_ns, kNsPerMs + 208'000);
}

TEST(Ardusim, QueueOverflowDropsAndCounts) {
  ChannelConfig c;
  c.model = ChannelModel::kArdusim80211a;
  Network net(c, 2, 1);
  net.SetPositions(0, std::vector<Vec3>{{0, 0, 0}, {10, 0, 0}});
  std::vector<Tx> txs;
  for (int i = 0; i < 400; ++i) txs.push_back(Tx{0, 0, 100});
  Drive(net, txs, kNsPerS);
  const Statistics s = net.GetStatistics();
  EXPECT_EQ(s.nodes[0].lost_queue_full, 49u);  // one on the air + 350 queued
  EXPECT_EQ(s.nodes[0].sent, 351u);
}

TEST(Ardusim, CarrierSensingSerialisesAndCollisionDetectionDrops) {
  ChannelConfig c;
  c.model = ChannelModel::kArdusim80211a;
  c.ardusim.loss_a_per_m2 = c.ardusim.loss_b_per_m = 0;  // only the medium loses frames
  const std::vector<Vec3> pos = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}};
  std::vector<Tx> txs;
  Periodic(txs, 0, kNsPerMs, 10 * kNsPerMs, 100);
  Periodic(txs, 2, kNsPerMs + 50'000, 10 * kNsPerMs, 100);
  {
    Network net(c, 3, 1);
    net.SetPositions(0, pos);
    const auto ds = Drive(net, txs, 2 * kNsPerS);
    EXPECT_EQ(Count(ds, 0, 1) + Count(ds, 2, 1), 200);  // node 2 waits for node 0
  }
  c.ardusim.carrier_sensing = false;
  {
    Network net(c, 3, 1);
    net.SetPositions(0, pos);
    const auto ds = Drive(net, txs, 2 * kNsPerS);
    EXPECT_EQ(Count(ds, 0, 1) + Count(ds, 2, 1), 0);  // overlapping at node 1
    EXPECT_EQ(net.GetStatistics().nodes[1].rx.lost_sinr, 200u);
  }
}

TEST(Validation, ErrorsNameTheKey) {
  ChannelConfig c;
  c.range.range_m = -1;
  try {
    Network net(c, 1, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "radio.range.range_m: must be > 0");
  }
  ChannelConfig a;
  a.model = ChannelModel::kArdusim80211a;
  Network ardusim(a, 2, 1);
  EXPECT_THROW(ardusim.Transmit(0, 0, std::vector<std::uint8_t>(1473)), std::invalid_argument);
  EXPECT_NO_THROW(ardusim.Transmit(0, 0, std::vector<std::uint8_t>(1472)));
  EXPECT_THROW(ardusim.Transmit(0, 2, {}), std::invalid_argument);  // no node 2
  EXPECT_THROW(ardusim.SetPositions(0, std::vector<Vec3>{{0, 0, 0}, {NAN, 0, 0}}),
               std::invalid_argument);
  ardusim.AdvanceTo(100);
  EXPECT_THROW(ardusim.Transmit(99, 0, {}), std::invalid_argument);  // before the clock
  ChannelConfig j;
  j.model = ChannelModel::kRange;
  j.jammers.push_back(JammerConfig{});
  EXPECT_THROW(Network(j, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim::netsim
