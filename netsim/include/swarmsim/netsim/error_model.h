// NIST OFDM error rate model (Pei & Stanforth 2007, as in ns-3's
// NistErrorRateModel): uncoded BER per modulation from the SINR, then the
// union bound of the convolutional code (rates 1/2, 2/3, 3/4) for the
// probability of a decoding error per bit, then success = (1 - pe)^bits.
#pragma once

#include <cstdint>

#include "swarmsim/netsim/phy.h"

namespace swarmsim::netsim {

// Uncoded bit error rate of `modulation` at linear SINR `sinr`.
double UncodedBer(Modulation modulation, double sinr);

// Probability that `bits` coded bits sent with `mode` at constant linear
// SINR `sinr` are all decoded correctly; 1 for bits <= 0.
double ChunkSuccessRate(const OfdmMode& mode, double sinr, double bits);

// Analytic packet error rate of a whole frame at constant linear SINR, with
// the chunks netsim uses: the SIGNAL field (24 bits at the basic mode) and the
// data part (duration after preamble and SIGNAL times rate).
double FramePacketErrorRate(PhyStandard standard, const OfdmMode& mode, std::int64_t psdu_bytes,
                            double sinr);

}  // namespace swarmsim::netsim
