// Deterministic random streams: splitmix64 seeding, xoshiro256++ generation,
// 53-bit uniforms and a hand-written Marsaglia polar normal draw, so that the
// same seed gives bit-identical sequences on every run and every libstdc++.
//
// Stream derivation (documented in docs/engine.md):
//   StreamSeed(seed, component, uav) = Mix(Mix(seed) ^ ((component << 32) | uav))
// where Mix is the splitmix64 finaliser. The xoshiro state is then filled with
// four successive splitmix64 outputs started from that stream seed.
#pragma once

#include <cstdint>

namespace swarmsim::engine {

// Random-stream components; the numeric value is part of the stream derivation.
enum class StreamId : std::uint32_t {
  kGnss = 1,      // GNSS horizontal/vertical Gauss-Markov error
  kBaro = 2,      // barometric altitude error
  kWind = 3,      // turbulence
  kVelocity = 4,  // velocity-estimate error
  kCamera = 5,    // camera image noise and exposure (vision/camera)
  kGround = 6,    // ground texture of the camera scene (uav 0: one world texture)
};

// The splitmix64 finaliser (bijective 64-bit mix).
std::uint64_t SplitMix64Mix(std::uint64_t z);

// Advances a splitmix64 state and returns the next output.
std::uint64_t SplitMix64Next(std::uint64_t& state);

// Seed of the stream for (component, uav) derived from the scenario seed.
std::uint64_t StreamSeed(std::uint64_t scenario_seed, StreamId component, std::uint32_t uav);

// A xoshiro256++ generator with uniform and normal draws.
class Rng {
 public:
  // Seeds the state from `stream_seed` with splitmix64.
  explicit Rng(std::uint64_t stream_seed = 0);
  // Next raw 64-bit output.
  std::uint64_t NextU64();
  // Uniform in [0, 1) with 53 random bits.
  double Uniform();
  // Standard normal N(0, 1) by the Marsaglia polar method (caches the spare).
  double Normal();

 private:
  std::uint64_t s_[4];      // xoshiro256++ state
  double spare_ = 0.0;      // second normal of the last polar pair
  bool has_spare_ = false;  // whether spare_ is valid
};

}  // namespace swarmsim::engine
