// Deterministic random streams (see random.h for the derivation).
#include "swarmsim/engine/random.h"

#include <cmath>

namespace swarmsim::engine {

std::uint64_t SplitMix64Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64Next(std::uint64_t& state) {
  state += 0x9e3779b97f4a7c15ULL;
  return SplitMix64Mix(state);
}

std::uint64_t StreamSeed(std::uint64_t scenario_seed, StreamId component, std::uint32_t uav) {
  const std::uint64_t key = (static_cast<std::uint64_t>(component) << 32) | uav;
  return SplitMix64Mix(SplitMix64Mix(scenario_seed) ^ key);
}

Rng::Rng(std::uint64_t stream_seed) {
  std::uint64_t sm = stream_seed;
  for (auto& s : s_) s = SplitMix64Next(sm);
}

std::uint64_t Rng::NextU64() {
  const auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
  const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

double Rng::Normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * Uniform() - 1.0;
    v = 2.0 * Uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

}  // namespace swarmsim::engine
