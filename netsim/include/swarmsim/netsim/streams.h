// The random streams of netsim: every draw comes from the one core family
// RandomStream(seed, StreamComponent::kNetsim, NetsimPurpose::k..., entity,
// counter) (swarmsim/core/random.h). The backoff and traffic streams are
// long-lived (they advance with use); every per-frame draw is counter-based, a
// fresh stream keyed by the frame, so that it never depends on how many other
// draws happened (culling, event order or other receivers cannot change it).
#pragma once

#include <cstdint>

namespace swarmsim::netsim {

/// What a netsim stream draws for; the (entity, counter) of its key in brackets.
enum class NetsimPurpose : std::uint32_t {
  kBackoff = 1,      ///< DCF backoff slots [node, 0]
  kTraffic = 2,      ///< standalone traffic: a flow's start phase [node, flow index]
  kPacketError = 3,  ///< dcf_80211 decoding decision of a frame [receiver, frame uid]
  kFading = 4,       ///< Nakagami fading of a frame [receiver, frame uid]
  kShadowing = 5,    ///< log-normal shadowing [lo << 32 | hi of the node pair, time block]
  kArdusimLoss = 6,  ///< ardusim_80211a loss draw of a frame [receiver, frame uid]
};

}  // namespace swarmsim::netsim
