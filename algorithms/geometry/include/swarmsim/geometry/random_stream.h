// A seeded, bit-stable random stream (splitmix64) with its own uniform draws,
// so that results do not depend on the standard library's distributions.
#pragma once

#include <cstdint>

namespace swarmsim::geometry {

// splitmix64 stream: same seed, same sequence on every platform.
class RandomStream {
 public:
  // Starts the stream at `seed`; any value is allowed.
  explicit RandomStream(std::uint64_t seed) : state_(seed) {}

  // Next raw 64-bit value.
  std::uint64_t NextU64() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  // Uniform double in [0, 1) with 53 random bits.
  double Uniform01() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

  // Uniform double in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }

  // Uniform integer in [0, n), n > 0, without modulo bias (rejection).
  std::uint64_t Below(std::uint64_t n) {
    const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
    std::uint64_t v = NextU64();
    while (v >= limit) v = NextU64();
    return v % n;
  }

 private:
  std::uint64_t state_;  // splitmix64 counter
};

// Derives an independent stream seed from a scenario seed and a stream id
// (component, purpose), by one splitmix64 step over their mix.
inline std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t stream_id) {
  RandomStream s(seed ^ (stream_id * 0xd1b54a32d192ed03ULL));
  return s.NextU64();
}

}  // namespace swarmsim::geometry
