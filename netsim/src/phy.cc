#include "swarmsim/netsim/phy.h"

#include <stdexcept>
#include <string>

namespace swarmsim::netsim {
namespace {

constexpr OfdmMode kModes20[] = {
    {6'000'000, 24, Modulation::kBpsk, CodeRate::kHalf},
    {9'000'000, 36, Modulation::kBpsk, CodeRate::kThreeQuarters},
    {12'000'000, 48, Modulation::kQpsk, CodeRate::kHalf},
    {18'000'000, 72, Modulation::kQpsk, CodeRate::kThreeQuarters},
    {24'000'000, 96, Modulation::kQam16, CodeRate::kHalf},
    {36'000'000, 144, Modulation::kQam16, CodeRate::kThreeQuarters},
    {48'000'000, 192, Modulation::kQam64, CodeRate::kTwoThirds},
    {54'000'000, 216, Modulation::kQam64, CodeRate::kThreeQuarters},
};

}  // namespace

PhyTiming TimingOf(PhyStandard standard) {
  if (standard == PhyStandard::k80211a) {
    return PhyTiming{9'000, 16'000, 16'000, 4'000, 4'000, 20e6, 15, 1023};
  }
  return PhyTiming{13'000, 32'000, 32'000, 8'000, 8'000, 10e6, 15, 1023};
}

OfdmMode ModeOf(PhyStandard standard, std::int64_t rate_bps) {
  const std::int64_t divisor = standard == PhyStandard::k80211a ? 1 : 2;
  for (OfdmMode m : kModes20) {
    m.rate_bps /= divisor;
    if (m.rate_bps == rate_bps) return m;
  }
  throw std::invalid_argument("rate_bps: " + std::to_string(rate_bps) + " is not an OFDM rate of " +
                              (standard == PhyStandard::k80211a
                                   ? "802.11a (6, 9, 12, 18, 24, 36, 48, 54 Mb/s)"
                                   : "802.11p (3, 4.5, 6, 9, 12, 18, 24, 27 Mb/s)"));
}

OfdmMode BasicModeOf(PhyStandard standard) {
  OfdmMode m = kModes20[0];
  if (standard == PhyStandard::k80211p) m.rate_bps /= 2;
  return m;
}

TimeNs FrameDurationNs(PhyStandard standard, const OfdmMode& mode, std::int64_t psdu_bytes) {
  const PhyTiming t = TimingOf(standard);
  const std::int64_t bits = 16 + 8 * psdu_bytes + 6;
  const std::int64_t symbols = (bits + mode.data_bits_per_symbol - 1) / mode.data_bits_per_symbol;
  return t.preamble_ns + t.signal_ns + t.symbol_ns * symbols;
}

TimeNs AifsNs(PhyStandard standard, int aifsn) {
  const PhyTiming t = TimingOf(standard);
  return t.sifs_ns + aifsn * t.slot_ns;
}

TimeNs EifsNs(PhyStandard standard) {
  return TimingOf(standard).sifs_ns + AifsNs(standard, 2) +
         FrameDurationNs(standard, BasicModeOf(standard), 14);
}

TimeNs ArdusimAirtimeNs(std::int64_t payload_bytes) {
  return 20'000 + 4'000 * ((payload_bytes + 61 + 2) / 3);
}

}  // namespace swarmsim::netsim
