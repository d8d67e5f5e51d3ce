// Random streams (see random.h for the derivation).
#include "swarmsim/core/random.h"

#include <cmath>

#include "swarmsim/core/check.h"

namespace swarmsim {

std::uint64_t Mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t RandomStream::Key(std::uint64_t seed, StreamComponent component,
                                std::uint32_t purpose, std::uint64_t entity,
                                std::uint64_t counter) {
  std::uint64_t k = Mix64(seed ^ 0x737761726d73696dULL);
  k = Mix64(k ^ ((static_cast<std::uint64_t>(component) << 32) | purpose));
  k = Mix64(k ^ entity);
  return Mix64(k ^ counter);
}

RandomStream::RandomStream(std::uint64_t key) {
  for (std::uint64_t& word : s_) {
    word = Mix64(key);
    key += 0x9e3779b97f4a7c15ULL;
  }
}

std::uint64_t RandomStream::NextU64() {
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

double RandomStream::Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

std::uint64_t RandomStream::UniformInt(std::uint64_t n) {
  SWARMSIM_DEMAND(n >= 1);
  // Reject the top partial block so that every residue is equally likely.
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t x;
  do {
    x = NextU64();
  } while (x >= limit);
  return x % n;
}

double RandomStream::Normal() {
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

double RandomStream::Exponential(double mean) { return -mean * std::log(1.0 - Uniform()); }

double RandomStream::Gamma(double shape) {
  SWARMSIM_DEMAND(shape > 0);
  if (shape < 1.0) {
    // Gamma(a) = Gamma(a + 1) * U^(1/a).
    const double g = Gamma(shape + 1.0);
    double u;
    do {
      u = Uniform();
    } while (u == 0.0);
    return g * std::exp(std::log(u) / shape);
  }
  const double d = shape - 1.0 / 3.0;
  const double c = 1.0 / std::sqrt(9.0 * d);
  for (;;) {
    double x, v;
    do {
      x = Normal();
      v = 1.0 + c * x;
    } while (v <= 0.0);
    v = v * v * v;
    const double u = Uniform();
    if (u < 1.0 - 0.0331 * x * x * x * x) return d * v;
    if (u > 0.0 && std::log(u) < 0.5 * x * x + d * (1.0 - v + std::log(v))) return d * v;
  }
}

}  // namespace swarmsim
