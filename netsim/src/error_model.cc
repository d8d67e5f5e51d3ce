#include "swarmsim/netsim/error_model.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace swarmsim::netsim {
namespace {

// Union bound of the first error event for the 802.11 K=7 code: factor x the sum
// of coefficients[i] d^(first_power + i x power_step), coefficients from Pei &
// Stanforth (tables 3.1.1, 3.1.2).
struct UnionBound {
  double factor;
  int first_power;
  int power_step;
  std::vector<double> coefficients;
};

const UnionBound& UnionBoundOf(CodeRate rate) {
  static const UnionBound half{.factor = 0.5,
                               .first_power = 10,
                               .power_step = 2,
                               .coefficients = {36.0, 211.0, 1404.0, 11633.0, 77433.0, 502690.0,
                                                3322763.0, 21292910.0, 134365911.0}};
  static const UnionBound two_thirds{.factor = 1.0 / (2.0 * 2.0),
                                     .first_power = 6,
                                     .power_step = 1,
                                     .coefficients = {3.0, 70.0, 285.0, 1276.0, 6160.0, 27128.0,
                                                      117019.0, 498860.0, 2103891.0, 8784123.0}};
  static const UnionBound three_quarters{
      .factor = 1.0 / (2.0 * 3.0),
      .first_power = 5,
      .power_step = 1,
      .coefficients = {42.0, 201.0, 1492.0, 10469.0, 62935.0, 379644.0, 2253373.0, 13073811.0,
                       75152755.0, 428005675.0}};
  switch (rate) {
    case CodeRate::kHalf:
      return half;
    case CodeRate::kTwoThirds:
      return two_thirds;
    case CodeRate::kThreeQuarters:
      return three_quarters;
  }
  return half;
}

double CodedPe(double p, CodeRate rate) {
  const double d = std::sqrt(4.0 * p * (1.0 - p));
  // Powers by multiplication (no pow): d^k for k = 0..26.
  double pw[27];
  pw[0] = 1.0;
  for (int k = 1; k < 27; ++k) pw[k] = pw[k - 1] * d;
  const UnionBound& bound = UnionBoundOf(rate);
  double sum = 0.0;
  for (std::size_t i = 0; i < bound.coefficients.size(); ++i)
    sum += bound.coefficients[i] * pw[bound.first_power + static_cast<int>(i) * bound.power_step];
  return std::min(bound.factor * sum, 1.0);
}

// Below this BER the union bound is < 1e-24 for every code rate, so 1 - pe
// rounds to exactly 1.0 and (1 - pe)^bits is exactly 1.0.
constexpr double kPerfectBer = 2.5e-11;

// A SINR from which UncodedBer(modulation, sinr) < kPerfectBer: the crossing
// found by bisection on UncodedBer itself, raised by 1 %. There the BER is some
// 20 % lower than at the crossing and falls further with the SINR, far more
// than the few ulp erfc may be off, so the shortcut it allows changes no result.
double PerfectSinr(Modulation modulation) {
  double lo = 0.0, hi = 1e4;  // UncodedBer(hi) is far below kPerfectBer for every modulation
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (UncodedBer(modulation, mid) < kPerfectBer ? hi : lo) = mid;
  }
  return 1.01 * hi;
}

double PerfectSinrOf(Modulation modulation) {
  static const double table[] = {PerfectSinr(Modulation::kBpsk), PerfectSinr(Modulation::kQpsk),
                                 PerfectSinr(Modulation::kQam16), PerfectSinr(Modulation::kQam64)};
  return table[static_cast<int>(modulation)];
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
  // Shortcuts that change no result (kPerfectBer): a SINR known to give a BER
  // below it without evaluating erfc, then the BER itself.
  if (sinr >= PerfectSinrOf(mode.modulation)) return 1.0;
  const double ber = UncodedBer(mode.modulation, std::max(sinr, 0.0));
  if (ber < kPerfectBer) return 1.0;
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
