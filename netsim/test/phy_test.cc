#include "swarmsim/netsim/phy.h"

#include <gtest/gtest.h>

namespace swarmsim::netsim {
namespace {

// The 802.11 formula written out independently:
// preamble + signal + symbol * ceil((16 + 8 * psdu + 6) / ndbps).
TimeNs Formula(double preamble_us, double signal_us, double symbol_us, int ndbps, int psdu) {
  const int bits = 16 + 8 * psdu + 6;
  const int symbols = (bits + ndbps - 1) / ndbps;
  return static_cast<TimeNs>((preamble_us + signal_us + symbol_us * symbols) * 1000);
}

TEST(Phy, HundredBytesAtSixMbpsIs208Microseconds) {
  // 100 B payload + 36 B (LLC/SNAP 8 + MAC 24 + FCS 4) = 136 B PSDU.
  EXPECT_EQ(FrameDurationNs(PhyStandard::k80211a, ModeOf(PhyStandard::k80211a, 6'000'000), 136),
            208'000);
}

TEST(Phy, FrameDurationsMatchTheFormulaAtEveryRateAndSeveralSizes) {
  const int ndbps[] = {24, 36, 48, 72, 96, 144, 192, 216};
  const std::int64_t rates_a[] = {6, 9, 12, 18, 24, 36, 48, 54};
  for (int i = 0; i < 8; ++i) {
    for (int psdu : {14, 64, 136, 536, 1536}) {
      EXPECT_EQ(FrameDurationNs(PhyStandard::k80211a,
                                ModeOf(PhyStandard::k80211a, rates_a[i] * 1'000'000), psdu),
                Formula(16, 4, 4, ndbps[i], psdu))
          << "11a rate " << rates_a[i] << " psdu " << psdu;
      EXPECT_EQ(FrameDurationNs(PhyStandard::k80211p,
                                ModeOf(PhyStandard::k80211p, rates_a[i] * 500'000), psdu),
                Formula(32, 8, 8, ndbps[i], psdu))
          << "11p rate " << rates_a[i] / 2.0 << " psdu " << psdu;
    }
  }
  // Spot values: 11p 3 Mb/s, 136 B: 40 + 8 * ceil(1110/24) = 416 us;
  // 11a 54 Mb/s 1536 B: 20 + 4 * ceil(12310/216) = 248 us.
  EXPECT_EQ(FrameDurationNs(PhyStandard::k80211p, ModeOf(PhyStandard::k80211p, 3'000'000), 136),
            416'000);
  EXPECT_EQ(FrameDurationNs(PhyStandard::k80211a, ModeOf(PhyStandard::k80211a, 54'000'000), 1536),
            248'000);
}

TEST(Phy, InterframeSpaces) {
  EXPECT_EQ(AifsNs(PhyStandard::k80211a, 2), 34'000);  // DIFS 11a
  EXPECT_EQ(AifsNs(PhyStandard::k80211p, 2), 58'000);  // DIFS 11p
  EXPECT_EQ(EifsNs(PhyStandard::k80211a), 94'000);     // SIFS + DIFS + ACK at 6 Mb/s
  EXPECT_EQ(EifsNs(PhyStandard::k80211p), 32'000 + 58'000 + 40'000 + 8'000 * 6);
}

TEST(Phy, RejectsRatesThatAreNotOfdm) {
  EXPECT_THROW(ModeOf(PhyStandard::k80211a, 11'000'000), std::invalid_argument);
  EXPECT_THROW(ModeOf(PhyStandard::k80211p, 54'000'000), std::invalid_argument);
}

TEST(Phy, ArdusimAirtime) {
  EXPECT_EQ(ArdusimAirtimeNs(0), 20'000 + 4'000 * 21);   // ceil(61/3) = 21
  EXPECT_EQ(ArdusimAirtimeNs(80), 20'000 + 4'000 * 47);  // ceil(141/3) = 47
  EXPECT_EQ(ArdusimAirtimeNs(1472), 20'000 + 4'000 * 511);
}

}  // namespace
}  // namespace swarmsim::netsim
