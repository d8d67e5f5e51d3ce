// Bit-stable random numbers for netsim.
//
// Every draw comes from an Rng (xoshiro256**, Blackman & Vigna 2018) whose
// 256-bit state is filled by SplitMix64 from a 64-bit key. Keys are derived
// from the scenario seed with StreamKey():
//
//   key = Mix64(Mix64(Mix64(seed ^ 0x6e657473696d0000) ^ a) + b) ^ c
//
// where Mix64 is the SplitMix64 finaliser. A per-node stream uses
// (a = node, b = purpose, c = 0); a per-event draw that must not depend on
// how many other draws happened (fading, packet error decisions) uses a
// counter key (a = frame uid, b = purpose, c = receiver), so culling or
// reordering other work cannot change it. The distributions below are
// written here (no std:: distribution), so results do not change with the
// C++ library; they use only +, *, /, sqrt (exact in IEEE 754) and log
// from libm.
#pragma once

#include <cstdint>

namespace swarmsim::netsim {

// What a random stream is used for; part of the stream key.
enum class RandomPurpose : std::uint64_t {
  kBackoff = 1,      // DCF backoff slot draws (per node stream)
  kTraffic = 2,      // standalone traffic start phases (per node stream)
  kPacketError = 3,  // success draw of a received frame (per frame, receiver)
  kFading = 4,       // Nakagami fading (per frame, receiver)
  kShadowing = 5,    // log-normal shadowing (per link pair, time block)
  kArdusimLoss = 6,  // ardusim_80211a loss draw (per frame, receiver)
  kJammer = 7,       // jammer phase (per jammer)
};

// SplitMix64 finaliser: a bijective 64-bit mix.
std::uint64_t Mix64(std::uint64_t x);

// The documented key derivation above.
std::uint64_t StreamKey(std::uint64_t seed, std::uint64_t a, RandomPurpose purpose,
                        std::uint64_t c = 0);

// xoshiro256** generator with hand-written, bit-stable distributions.
class Rng {
 public:
  // Seeds the state from `key` through SplitMix64.
  explicit Rng(std::uint64_t key);

  // Next raw 64-bit output.
  std::uint64_t Next();
  // Uniform double in [0, 1) from the top 53 bits.
  double Uniform01();
  // Uniform integer in [0, n); n > 0; unbiased (rejection).
  std::uint64_t UniformInt(std::uint64_t n);
  // Standard normal (Marsaglia polar method).
  double Normal();
  // Exponential with the given mean.
  double Exponential(double mean);
  // Gamma(shape, scale 1) by Marsaglia & Tsang; shape > 0.
  double Gamma(double shape);

 private:
  std::uint64_t s_[4];
};

}  // namespace swarmsim::netsim
