#include "swarmsim/netsim/error_model.h"

#include <algorithm>
#include <cmath>

namespace swarmsim::netsim {
namespace {

// Union bound of the first error event for the 802.11 K=7 code,
// coefficients from Pei & Stanforth (tables 3.1.1, 3.1.2).
double CodedPe(double p, CodeRate rate) {
  const double d = std::sqrt(4.0 * p * (1.0 - p));
  // Powers by multiplication (no pow): d^k for k = 0..26.
  double pw[27];
  pw[0] = 1.0;
  for (int k = 1; k < 27; ++k) pw[k] = pw[k - 1] * d;
  double pe = 1.0;
  switch (rate) {
    case CodeRate::kHalf:
      pe = 0.5 *
           (36.0 * pw[10] + 211.0 * pw[12] + 1404.0 * pw[14] + 11633.0 * pw[16] + 77433.0 * pw[18] +
            502690.0 * pw[20] + 3322763.0 * pw[22] + 21292910.0 * pw[24] + 134365911.0 * pw[26]);
      break;
    case CodeRate::kTwoThirds:
      pe = 1.0 / (2.0 * 2.0) *
           (3.0 * pw[6] + 70.0 * pw[7] + 285.0 * pw[8] + 1276.0 * pw[9] + 6160.0 * pw[10] +
            27128.0 * pw[11] + 117019.0 * pw[12] + 498860.0 * pw[13] + 2103891.0 * pw[14] +
            8784123.0 * pw[15]);
      break;
    case CodeRate::kThreeQuarters:
      pe = 1.0 / (2.0 * 3.0) *
           (42.0 * pw[5] + 201.0 * pw[6] + 1492.0 * pw[7] + 10469.0 * pw[8] + 62935.0 * pw[9] +
            379644.0 * pw[10] + 2253373.0 * pw[11] + 13073811.0 * pw[12] + 75152755.0 * pw[13] +
            428005675.0 * pw[14]);
      break;
  }
  return std::min(pe, 1.0);
}

}  // namespace

double UncodedBer(Modulation modulation, double sinr) {
  switch (modulation) {
    case Modulation::kBpsk:
      return 0.5 * std::erfc(std::sqrt(sinr));
    case Modulation::kQpsk:
      return 0.5 * std::erfc(std::sqrt(sinr / 2.0));
    case Modulation::kQam16:
      return 0.75 * 0.5 * std::erfc(std::sqrt(sinr / (5.0 * 2.0)));
    case Modulation::kQam64:
      return 7.0 / 12.0 * 0.5 * std::erfc(std::sqrt(sinr / (21.0 * 2.0)));
  }
  return 0.5;
}

double ChunkSuccessRate(const OfdmMode& mode, double sinr, double bits) {
  if (bits <= 0.0) return 1.0;
  const double ber = UncodedBer(mode.modulation, std::max(sinr, 0.0));
  // Below this BER the union bound is < 1e-24 for every code rate, so
  // 1 - pe rounds to exactly 1.0 and the full computation would return 1.0
  // too: a shortcut that changes no result.
  if (ber < 2.5e-11) return 1.0;
  const double pe = CodedPe(ber, mode.code_rate);
  return std::pow(1.0 - pe, bits);
}

double FramePacketErrorRate(PhyStandard standard, const OfdmMode& mode, std::int64_t psdu_bytes,
                            double sinr) {
  const PhyTiming t = TimingOf(standard);
  const TimeNs duration = FrameDurationNs(standard, mode, psdu_bytes);
  const OfdmMode basic = BasicModeOf(standard);
  const double header_bits = NsToSeconds(t.signal_ns) * static_cast<double>(basic.rate_bps);
  const double data_bits =
      NsToSeconds(duration - t.preamble_ns - t.signal_ns) * static_cast<double>(mode.rate_bps);
  return 1.0 - ChunkSuccessRate(basic, sinr, header_bits) * ChunkSuccessRate(mode, sinr, data_bits);
}

}  // namespace swarmsim::netsim
