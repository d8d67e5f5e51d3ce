// IEEE 802.11 OFDM PHY timing (clause 17): 802.11a at 20 MHz and 802.11p at
// 10 MHz, and ArduSim's airtime formula.
//
// PSDU convention: PSDU = payload + mac_overhead_bytes, where the default
// overhead 36 B = 8 B LLC/SNAP + 24 B MAC header + 4 B FCS, as ns-3 sends a
// UDP payload over WifiNetDevice (the IP/UDP headers are part of `payload`
// if the caller wants them). Frame duration:
//   T = T_preamble + T_signal + T_sym * ceil((16 + 8 * PSDU + 6) / N_DBPS)
// e.g. 100 B payload, 6 Mb/s, 20 MHz: 16 + 4 + 4 * ceil(1110 / 24) = 208 us.
#pragma once

#include <cstdint>
#include <string_view>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/time.h"

namespace swarmsim::netsim {

// Which OFDM PHY.
enum class PhyStandard { k80211a, k80211p };

// The names of the PHY standards: "80211a", "80211p".
const EnumTable<PhyStandard>& PhyStandardNames();

// Modulation of an OFDM rate.
enum class Modulation { kBpsk, kQpsk, kQam16, kQam64 };

// Convolutional code rate of an OFDM rate.
enum class CodeRate { kHalf, kTwoThirds, kThreeQuarters };

// One OFDM data rate.
struct OfdmMode {
  std::int64_t rate_bps;     // data rate, bit/s
  int data_bits_per_symbol;  // N_DBPS
  Modulation modulation;     // constellation
  CodeRate code_rate;        // coding rate
};

// Timing constants of a PHY standard (IEEE 802.11-2016 Table 17-21).
struct PhyTiming {
  TimeNs slot_ns;       // aSlotTime
  TimeNs sifs_ns;       // aSIFSTime
  TimeNs preamble_ns;   // PLCP preamble (short + long training)
  TimeNs signal_ns;     // SIGNAL field
  TimeNs symbol_ns;     // OFDM symbol
  double bandwidth_hz;  // channel width
  int cw_min;           // aCWmin
  int cw_max;           // aCWmax
};

// Timing constants for `standard`.
PhyTiming TimingOf(PhyStandard standard);

// The OFDM mode with data rate `rate_bps` for `standard`: 802.11a 6, 9, 12,
// 18, 24, 36, 48, 54 Mb/s; 802.11p 3, 4.5, 6, 9, 12, 18, 24, 27 Mb/s.
// Throws std::invalid_argument for any other rate.
OfdmMode ModeOf(PhyStandard standard, std::int64_t rate_bps);

// The lowest (basic) mode of `standard` (6 Mb/s for 11a, 3 Mb/s for 11p).
OfdmMode BasicModeOf(PhyStandard standard);

// Duration of a PPDU carrying `psdu_bytes` at `mode`, formula above.
TimeNs FrameDurationNs(PhyStandard standard, const OfdmMode& mode, std::int64_t psdu_bytes);

// DIFS/AIFS = SIFS + aifsn * slot.
TimeNs AifsNs(PhyStandard standard, int aifsn);

// EIFS = SIFS + DIFS + duration of a 14 B ACK at the basic rate (94 us for 11a).
TimeNs EifsNs(PhyStandard standard);

// ArduSim's 802.11a airtime: 20 us + 4 us * ceil((payload_bytes + 61) / 3).
TimeNs ArdusimAirtimeNs(std::int64_t payload_bytes);

}  // namespace swarmsim::netsim
