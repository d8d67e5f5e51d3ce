// Random streams: one family for every component. A stream is identified by a
// key (seed, component, purpose, entity, counter) and is independent of every
// other stream, so adding draws to one never changes another.
//
// Key derivation, with Mix the SplitMix64 finaliser of (z + 0x9e3779b97f4a7c15):
//
//   k = Mix(seed ^ 0x737761726d73696d)            ("swarmsim")
//   k = Mix(k ^ (component << 32 | purpose))
//   k = Mix(k ^ entity)
//   k = Mix(k ^ counter)
//
// The generator is xoshiro256++ (Blackman & Vigna 2018), its state filled by
// four SplitMix64 steps from k. Long-lived streams use (entity = UAV or node,
// counter = 0); a draw that must not depend on how many other draws happened
// (the fading or the error decision of one frame at one receiver) is
// counter-based: a fresh stream keyed by (entity = receiver, counter = frame uid).
//
// The distributions are written here, not taken from <random>, so results are
// the same with every C++ library; they use +, *, /, sqrt (exact in IEEE 754)
// and log and exp from libm.
#pragma once

#include <cstdint>
#include <type_traits>

namespace swarmsim {

/// Which component draws; part of every stream key.
enum class StreamComponent : std::uint32_t {
  kEngine = 1,    ///< sensors, wind
  kNetsim = 2,    ///< MAC backoff, shadowing, fading, packet errors, jammers, traffic
  kVision = 3,    ///< camera noise and exposure, ground texture
  kWorld = 4,     ///< synthetic terrain
  kPlanning = 5,  ///< random formations and assignments, ground layouts
  kModule = 6,    ///< algorithm modules' own streams (entity = module index << 32 | UAV)
  kBus = 7,       ///< injected bus loss (testing)
};

/// The SplitMix64 finaliser of (z + 0x9e3779b97f4a7c15): a bijective 64-bit mix.
std::uint64_t Mix64(std::uint64_t z);

/// A deterministic random stream with bit-stable distributions. Copyable (a copy
/// continues the same sequence independently).
class RandomStream {
 public:
  /// The key of stream (seed, component, purpose, entity, counter), derivation above.
  static std::uint64_t Key(std::uint64_t seed, StreamComponent component, std::uint32_t purpose,
                           std::uint64_t entity = 0, std::uint64_t counter = 0);

  /// The stream of key 0; members default-constructed this way are given their keyed stream later.
  RandomStream() : RandomStream(std::uint64_t{0}) {}
  /// The stream of an already derived `key`.
  explicit RandomStream(std::uint64_t key);
  /// The stream (seed, component, purpose, entity, counter); `purpose` is the
  /// component's own enumeration of what the draws are for.
  template <class Purpose>
  requires std::is_enum_v<Purpose> RandomStream(std::uint64_t seed, StreamComponent component,
                                                Purpose purpose, std::uint64_t entity = 0,
                                                std::uint64_t counter = 0)
      : RandomStream(Key(seed, component, static_cast<std::uint32_t>(purpose), entity, counter)) {}

  /// Next raw 64-bit output.
  std::uint64_t NextU64();
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [0, n) without modulo bias (rejection); n >= 1 (aborts otherwise).
  std::uint64_t UniformInt(std::uint64_t n);
  /// Standard normal N(0, 1), Marsaglia's polar method (the pair's second value is
  /// kept for the next call).
  double Normal();
  /// Exponential with mean `mean`.
  double Exponential(double mean);
  /// Gamma(shape, scale 1), Marsaglia & Tsang; shape > 0.
  double Gamma(double shape);

 private:
  std::uint64_t s_[4];      // xoshiro256++ state
  double spare_ = 0.0;      // second normal of the last polar pair
  bool has_spare_ = false;  // whether spare_ is valid
};

}  // namespace swarmsim
