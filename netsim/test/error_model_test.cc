#include "swarmsim/netsim/error_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace swarmsim::netsim {
namespace {

double Db(double db) { return std::pow(10.0, db / 10.0); }

TEST(ErrorModel, UncodedBerMatchesClosedForms) {
  // BPSK at 0 dB: 0.5 erfc(1) = 0.0786496.
  EXPECT_NEAR(UncodedBer(Modulation::kBpsk, 1.0), 0.0786496, 1e-6);
  EXPECT_NEAR(UncodedBer(Modulation::kQpsk, 2.0), 0.0786496, 1e-6);
}

TEST(ErrorModel, PerFallsWithSinrAndRisesWithRate) {
  const OfdmMode m6 = ModeOf(PhyStandard::k80211a, 6'000'000);
  const OfdmMode m54 = ModeOf(PhyStandard::k80211a, 54'000'000);
  double last = 1.0;
  for (double db = -2; db <= 12; db += 0.5) {
    const double per = FramePacketErrorRate(PhyStandard::k80211a, m6, 136, Db(db));
    EXPECT_LE(per, last + 1e-12);
    last = per;
  }
  EXPECT_GT(FramePacketErrorRate(PhyStandard::k80211a, m6, 136, Db(0)), 0.99);
  EXPECT_LT(FramePacketErrorRate(PhyStandard::k80211a, m6, 136, Db(6)), 1e-3);
  EXPECT_GT(FramePacketErrorRate(PhyStandard::k80211a, m54, 136, Db(12)), 0.9);
}

// SINR at which the 136 B frame has 10 % PER (about 3.3 dB for BPSK 1/2 and
// 6.3 dB for QPSK 1/2 in ns-3's NIST curves, src/wifi/model/nist-error-rate-model.cc).
double SinrForTenPercentDb(const OfdmMode& mode) {
  double lo = -5, hi = 30;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (FramePacketErrorRate(PhyStandard::k80211a, mode, 136, Db(mid)) > 0.1 ? lo : hi) = mid;
  }
  return hi;
}

TEST(ErrorModel, TenPercentPerThresholds) {
  const double bpsk = SinrForTenPercentDb(ModeOf(PhyStandard::k80211a, 6'000'000));
  const double qpsk = SinrForTenPercentDb(ModeOf(PhyStandard::k80211a, 12'000'000));
  std::printf("  10 %% PER of 136 B: BPSK 1/2 %.2f dB, QPSK 1/2 %.2f dB\n", bpsk, qpsk);
  EXPECT_NEAR(bpsk, 3.3, 0.1);
  EXPECT_NEAR(qpsk, 6.3, 0.1);
}

}  // namespace
}  // namespace swarmsim::netsim
