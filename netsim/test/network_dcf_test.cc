// dcf_80211 behaviour with numbers: PER vs distance, hidden terminals,
// carrier sense and equal backoff, queue overflow, jammer.
#include <gtest/gtest.h>

#include <cmath>

#include "swarmsim/core/random.h"
#include "swarmsim/netsim/error_model.h"
#include "swarmsim/netsim/network.h"
#include "test_util.h"

namespace swarmsim::netsim {
namespace {

using testing::Count;
using testing::DcfConfig;
using testing::Drive;
using testing::Periodic;
using testing::Tx;

double DbToLinear(double db) { return std::pow(10.0, db / 10.0); }

TEST(Dcf, DeliveryRatioAgainstDistanceMatchesAnalyticPer) {
  // Sync at the sensitivity so the error model, not a threshold, decides.
  ChannelConfig c = DcfConfig(-101.0);
  const double noise = testing::NoiseOf(c);
  const double snrs_db[] = {0.5, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0};
  const int receivers = 7;
  std::vector<Vec3> pos(1 + receivers);
  for (int i = 0; i < receivers; ++i) {
    const double d = testing::DistanceForDbm(c, noise + snrs_db[i]);
    const double a = 2.0 * M_PI * i / receivers;
    pos[1 + i] = Vec3{d * std::cos(a), d * std::sin(a), 50.0};
  }
  pos[0] = Vec3{0, 0, 50.0};
  Network net(c, 1 + receivers, 11);
  net.SetPositions(0, pos);
  const int n = 10000;
  std::vector<Tx> txs;
  Periodic(txs, 0, kNsPerMs, 10 * kNsPerMs, n);
  const auto ds = Drive(net, txs, n * 10 * kNsPerMs + kNsPerMs);
  const OfdmMode mode = ModeOf(c.dcf.standard, c.dcf.rate_bps);
  bool spans_low = false, spans_high = false;
  for (int i = 0; i < receivers; ++i) {
    const double snr = DbToLinear(net.MeanRxPowerDbm(0, 1 + i) - noise);
    const double per = FramePacketErrorRate(c.dcf.standard, mode, 136, snr);
    const double measured = 1.0 - static_cast<double>(Count(ds, 0, 1 + i)) / n;
    std::printf("  snr %.2f dB  d %.1f m  analytic PER %.4f  measured %.4f\n", 10 * std::log10(snr),
                (pos[0] - pos[1 + i]).norm(), per, measured);
    EXPECT_NEAR(measured, per, 0.02) << "receiver " << i;
    spans_low |= per < 0.02;
    spans_high |= per > 0.98;
  }
  EXPECT_TRUE(spans_low && spans_high) << "distances must span PER 0..1";
}

TEST(Dcf, HiddenTerminalsCollideAtTheReceiverBetweenThem) {
  ChannelConfig c = DcfConfig();
  // A - R - B on a line, 100 m apart: R syncs on both (-80.7 dBm), A and B
  // hear each other only at -89.7 dBm, below preamble detection and CCA.
  Network net(c, 3, 5);
  const std::vector<Vec3> pos = {{-100, 0, 30}, {0, 0, 30}, {100, 0, 30}};
  net.SetPositions(0, pos);
  RandomStream rng(99);
  const int n = 10000;
  const TimeNs period = 10 * kNsPerMs;
  const TimeNs airtime = 208'000;
  std::vector<Tx> txs;
  int overlaps = 0;
  for (int k = 0; k < n; ++k) {
    const TimeNs ta = k * period + static_cast<TimeNs>(rng.UniformInt(9'500'000));
    const TimeNs tb = k * period + static_cast<TimeNs>(rng.UniformInt(9'500'000));
    txs.push_back(Tx{ta, 0, 100});
    txs.push_back(Tx{tb, 2, 100});
    if (std::llabs(ta - tb) < airtime) ++overlaps;
  }
  const auto ds = Drive(net, txs, n * period + period);
  const Statistics s = net.GetStatistics();
  const int delivered = Count(ds, 0, 1) + Count(ds, 2, 1);
  std::printf("  overlapping pairs %d (%.2f %%), delivered at R %d of %d, lost_sinr %llu\n",
              overlaps, 100.0 * overlaps / n, delivered, 2 * n,
              static_cast<unsigned long long>(s.nodes[1].rx.lost_sinr));
  EXPECT_EQ(s.nodes[0].sent, static_cast<std::uint64_t>(n));  // nobody defers
  EXPECT_EQ(s.nodes[2].sent, static_cast<std::uint64_t>(n));
  EXPECT_GT(overlaps, 200);
  EXPECT_NEAR(static_cast<double>(s.nodes[1].rx.lost_sinr), 2.0 * overlaps, 0.02 * 2 * overlaps);
  EXPECT_EQ(delivered + static_cast<int>(s.nodes[1].rx.lost_sinr), 2 * n);
  EXPECT_EQ(Count(ds, 0, 2), 0);  // A and B never receive each other
}

TEST(Dcf, NodesInCarrierSenseRangeDeferAndCollideOnlyOnEqualBackoff) {
  ChannelConfig c = DcfConfig();
  // C triggers a round with a long frame; A and B get a frame while it is on
  // the air, so both draw a backoff in [0, CWmin] and count down after it.
  Network net(c, 3, 21);
  const std::vector<Vec3> pos = {{-50, 0, 30}, {0, 20, 30}, {50, 0, 30}};  // A, C, B
  net.SetPositions(0, pos);
  const int n = 10000;
  const TimeNs period = 10 * kNsPerMs;
  std::vector<Tx> txs;
  Periodic(txs, 1, 0, period, n, 1000);
  Periodic(txs, 0, 100'000, period, n);
  Periodic(txs, 2, 100'000, period, n);
  const auto ds = Drive(net, txs, n * period);
  const Statistics s = net.GetStatistics();
  const double cw = 15.0;
  const double p_equal = 1.0 / (cw + 1.0);  // P(two uniform draws on {0..15} are equal)
  const double collided_ab = static_cast<double>(s.nodes[2].rx.lost_rx_busy_tx) / n;
  const double collided_ba = static_cast<double>(s.nodes[0].rx.lost_rx_busy_tx) / n;
  std::printf(
      "  P(equal backoff) %.4f, A->B lost (B transmitting) %.4f, B->A %.4f, delivered A->B %d\n",
      p_equal, collided_ab, collided_ba, Count(ds, 0, 2));
  const double sigma = std::sqrt(p_equal * (1 - p_equal) / n);
  EXPECT_NEAR(collided_ab, p_equal, 3 * sigma);
  EXPECT_EQ(s.nodes[0].rx.lost_rx_busy_tx, s.nodes[2].rx.lost_rx_busy_tx);  // symmetric
  EXPECT_EQ(s.nodes[2].rx.lost_sinr, 0u);  // otherwise they defer: no collision
  EXPECT_EQ(Count(ds, 0, 2) + static_cast<int>(s.nodes[2].rx.lost_rx_busy_tx), n);
  EXPECT_EQ(Count(ds, 1, 0), n);  // the trigger always gets through
}

// Start of R's transmission after A's frame, seen through C's reception:
// with CWmin = 0 the only wait is the IFS, DIFS after a good frame and EIFS
// after an errored one.
TimeNs IfsAfterFrameFrom(double distance_ar_m) {
  ChannelConfig c = DcfConfig(-101.0);  // R locks on weak frames too
  c.dcf.cw_min = 0;
  Network net(c, 3, 4);
  const std::vector<Vec3> pos = {{distance_ar_m, 0, 30}, {0, 0, 30}, {0, 10, 30}};  // A, R, C
  net.SetPositions(0, pos);
  const auto ds = Drive(net, {Tx{kNsPerMs, 0, 100}, Tx{kNsPerMs + 100'000, 1, 100}}, 20 * kNsPerMs);
  const auto prop = [&](int a, int b) {
    return SecondsToNs((pos[a] - pos[b]).norm() / kSpeedOfLightMps);
  };
  for (const Delivery& d : ds) {
    if (d.sender == 1 && d.receiver == 2) {
      const TimeNs a_end_at_r = kNsPerMs + prop(0, 1) + 208'000;
      const TimeNs r_start = d.t_rx_ns - 208'000 - prop(1, 2);
      return r_start - a_end_at_r;
    }
  }
  return -1;
}

TEST(Dcf, DeferDifsAfterAGoodFrameAndEifsAfterAnErroredOne) {
  ChannelConfig c = DcfConfig(-101.0);
  const double weak_m = testing::DistanceForDbm(c, testing::NoiseOf(c) + 0.5);  // PER ~ 1
  EXPECT_EQ(IfsAfterFrameFrom(50.0), 34'000);
  EXPECT_EQ(IfsAfterFrameFrom(weak_m), 94'000);
}

TEST(Dcf, CaptureSwitchesToAStrongerFrameOnlyWhenEnabled) {
  for (bool capture : {false, true}) {
    ChannelConfig c = DcfConfig();
    c.dcf.capture = capture;
    // A at 100 m from R (-80.7 dBm), B at 21.5 m (-60.7 dBm, 20 dB stronger)
    // on the other side, starting 5 us later. A and B are 121.5 m apart:
    // -83.2 dBm, under preamble detection and CCA, so B does not defer.
    Network net(c, 3, 4);
    net.SetPositions(0, std::vector<Vec3>{{-100, 0, 30}, {0, 0, 30}, {21.5, 0, 30}});
    std::vector<Tx> txs;
    Periodic(txs, 0, kNsPerMs, 10 * kNsPerMs, 100);
    Periodic(txs, 2, kNsPerMs + 5'000, 10 * kNsPerMs, 100);
    const auto ds = Drive(net, txs, kNsPerS + kNsPerMs);
    EXPECT_EQ(Count(ds, 0, 1), 0) << "capture " << capture;
    EXPECT_EQ(Count(ds, 2, 1), capture ? 100 : 0) << "capture " << capture;
  }
}

TEST(Dcf, Ieee80211pTimingEndToEnd) {
  ChannelConfig c = DcfConfig();
  c.dcf.standard = PhyStandard::k80211p;
  c.dcf.rate_bps = 6'000'000;
  c.propagation.frequency_hz = 5.9e9;
  Network net(c, 2, 1);
  net.SetPositions(0, std::vector<Vec3>{{0, 0, 10}, {30, 0, 10}});
  const auto ds = Drive(net, {Tx{5 * kNsPerMs, 0, 100}}, 20 * kNsPerMs);
  ASSERT_EQ(ds.size(), 1u);
  // Idle medium: sent at once; 40 us + 8 us * ceil(1110 / 48) = 232 us, + 100 ns for 30 m.
  EXPECT_EQ(ds[0].t_rx_ns, 5 * kNsPerMs + 232'000 + 100);
}

// Received powers of `n` frames over a 20 m link (SNR about 45 dB, so even
// deep fades are decoded).
std::vector<double> RxPowersDbm(const ChannelConfig& c, int n, double* mean_dbm) {
  Network net(c, 2, 17);
  net.SetPositions(0, std::vector<Vec3>{{0, 0, 10}, {20, 0, 10}});
  std::vector<Tx> txs;
  Periodic(txs, 0, kNsPerMs, 10 * kNsPerMs, n);
  const auto ds = Drive(net, txs, n * 10 * kNsPerMs + kNsPerMs);
  *mean_dbm = net.MeanRxPowerDbm(0, 1);
  std::vector<double> out;
  for (const Delivery& d : ds) out.push_back(d.rx_power_dbm);
  return out;
}

TEST(Dcf, NakagamiFadingHasUnitMeanGainAndVarianceOneOverM) {
  ChannelConfig c = DcfConfig();
  c.propagation.nakagami = true;  // m0 = 1.5 below 80 m
  double mean_dbm = 0;
  const int n = 20000;
  const auto p = RxPowersDbm(c, n, &mean_dbm);
  ASSERT_GE(static_cast<int>(p.size()), n - 20);  // fades below -45 dB are lost
  double s = 0, s2 = 0;
  for (double dbm : p) {
    const double g = DbToLinear(dbm - mean_dbm);
    s += g;
    s2 += g * g;
  }
  const double mean = s / p.size(), var = s2 / p.size() - mean * mean;
  std::printf("  Nakagami m = 1.5: mean gain %.4f (1), variance %.4f (%.4f)\n", mean, var, 1 / 1.5);
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(var, 1.0 / 1.5, 0.04);
}

TEST(Dcf, ShadowingHasTheConfiguredSigmaAndCoherence) {
  ChannelConfig c = DcfConfig();
  c.propagation.shadowing_sigma_db = 6.0;
  c.propagation.shadowing_coherence_ns = 10 * kNsPerMs;  // a new draw every frame
  double mean_dbm = 0;
  const int n = 20000;
  const auto p = RxPowersDbm(c, n, &mean_dbm);
  ASSERT_GE(static_cast<int>(p.size()), n - 20);
  double s = 0, s2 = 0;
  for (double dbm : p) {
    s += dbm - mean_dbm;
    s2 += (dbm - mean_dbm) * (dbm - mean_dbm);
  }
  const double mean = s / p.size(), sd = std::sqrt(s2 / p.size() - mean * mean);
  std::printf("  shadowing: mean %.3f dB (0), sigma %.3f dB (6)\n", mean, sd);
  EXPECT_NEAR(mean, 0.0, 0.15);
  EXPECT_NEAR(sd, 6.0, 0.15);
  // With the default 1 s coherence the 100 frames of one second share a draw.
  c.propagation.shadowing_coherence_ns = kNsPerS;
  const auto q = RxPowersDbm(c, 300, &mean_dbm);
  ASSERT_EQ(q.size(), 300u);
  EXPECT_EQ(q[0], q[98]);
  EXPECT_NE(q[0], q[150]);
}

TEST(Dcf, QueueOverflowDropsAndCounts) {
  ChannelConfig c = DcfConfig();
  c.dcf.queue_packets = 10;
  Network net(c, 2, 3);
  net.SetPositions(0, std::vector<Vec3>{{0, 0, 10}, {30, 0, 10}});
  std::vector<Tx> txs;
  for (int i = 0; i < 50; ++i) txs.push_back(Tx{0, 0, 100});
  const auto ds = Drive(net, txs, 100 * kNsPerMs);
  const Statistics s = net.GetStatistics();
  EXPECT_EQ(s.nodes[0].enqueued, 10u);
  EXPECT_EQ(s.nodes[0].lost_queue_full, 40u);
  EXPECT_EQ(s.nodes[0].sent, 10u);
  EXPECT_EQ(Count(ds, 0, 1), 10);
  // Queueing delay grows frame by frame: the last waited for nine frames.
  EXPECT_GT(s.nodes[1].rx.queueing_ns, 9 * 208'000);
}

// Delivery ratio of A -> R with a jammer at `jammer`, duty `duty`.
struct JamResult {
  double measured;
  double predicted;
};
JamResult RunJammer(double duty) {
  ChannelConfig c = DcfConfig();
  const Vec3 a{0, 0, 20}, r{60, 0, 20};
  // Put the jammer 15 m behind R so that the SINR at R is about 2.9 dB
  // while A, 75 m from it, hears it at -98 dBm, far below CCA (-62 dBm).
  JammerConfig j;
  j.x_m = 75;
  j.z_m = 20;
  j.tx_power_dbm = 0;
  j.duty_cycle = duty;
  j.period_ns = 100 * kNsPerMs;
  c.jammers.push_back(j);
  Network net(c, 2, 8);
  net.SetPositions(0, std::vector<Vec3>{a, r});
  const double noise_mw = DbmToMw(testing::NoiseOf(c));
  const double jam_mw = DbmToMw(j.tx_power_dbm + c.dcf.rx_gain_dbi -
                                PathLossDb(c.propagation, Vec3{j.x_m, j.y_m, j.z_m}, r));
  const int n = 10000;
  std::vector<Tx> txs;
  Periodic(txs, 0, kNsPerMs, 10 * kNsPerMs, n);  // never straddles an on/off edge
  const auto ds = Drive(net, txs, n * 10 * kNsPerMs + kNsPerMs);
  // After Drive: positions apply when the kernel runs.
  const double sig_mw = DbmToMw(net.MeanRxPowerDbm(0, 1));
  const double sinr = sig_mw / (noise_mw + jam_mw);
  const double per =
      FramePacketErrorRate(c.dcf.standard, ModeOf(c.dcf.standard, c.dcf.rate_bps), 136, sinr);
  const double measured = static_cast<double>(Count(ds, 0, 1)) / n;
  const double predicted = duty * (1.0 - per) + (1.0 - duty);
  std::printf(
      "  duty %.2f  SINR %.2f dB  PER(jammed) %.4f  predicted delivery %.4f  measured %.4f\n", duty,
      10 * std::log10(sinr), per, predicted, measured);
  return {measured, predicted};
}

TEST(Dcf, JammerDrivesDeliveryDownByWhatItsSinrPredicts) {
  const JamResult full = RunJammer(1.0);
  EXPECT_NEAR(full.measured, full.predicted, 0.02);
  EXPECT_LT(full.measured, 0.9);
  EXPECT_GT(full.measured, 0.1);
  const JamResult half = RunJammer(0.5);
  EXPECT_NEAR(half.measured, half.predicted, 0.02);
}

TEST(Dcf, RadioOffLosesFramesAndCountsThem) {
  ChannelConfig c = DcfConfig();
  Network net(c, 2, 3);
  net.SetPositions(0, std::vector<Vec3>{{0, 0, 10}, {30, 0, 10}});
  net.SetRadioEnabled(kNsPerS, 1, false);
  net.SetRadioEnabled(2 * kNsPerS, 1, true);
  std::vector<Tx> txs;
  Periodic(txs, 0, kNsPerMs, 10 * kNsPerMs, 300);
  const auto ds = Drive(net, txs, 3 * kNsPerS);
  const Statistics s = net.GetStatistics();
  EXPECT_EQ(Count(ds, 0, 1), 200);
  EXPECT_EQ(s.nodes[1].rx.lost_radio_off, 100u);
  for (const Delivery& d : ds) EXPECT_FALSE(d.t_rx_ns > kNsPerS && d.t_rx_ns < 2 * kNsPerS);
}

}  // namespace
}  // namespace swarmsim::netsim
