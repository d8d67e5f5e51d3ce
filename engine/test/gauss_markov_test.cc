// Gauss-Markov error processes: stationary sigma and bounded rate.
#include "gauss_markov.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace swarmsim::engine {
namespace {

TEST(GaussMarkov, SmoothedProcessHasTheConfiguredSigmaAndABoundedRate) {
  const double dt = 0.1, sigma = 1.5, tau = 30.0, tau_s = 5.0;
  const SmoothGaussMarkovModel m = MakeSmoothGaussMarkov(sigma, tau, tau_s, dt);
  const GaussMarkovModel plain = MakeGaussMarkov(sigma, tau, dt);
  double sum2 = 0, rate2 = 0, plain_rate2 = 0;
  const int n = 2000000;  // 200000 s, ~6700 correlation times
  RandomStream rng(11), rng2(12);
  SmoothGaussMarkovState s;
  SmoothGaussMarkovInit(m, s, rng);
  double e = GaussMarkovInit(plain, rng2);
  for (int k = 0; k < n; ++k) {
    const double prev = s.e2, prev_plain = e;
    SmoothGaussMarkovStep(m, s, rng);
    e = GaussMarkovStep(plain, e, rng2);
    sum2 += s.e2 * s.e2;
    rate2 += (s.e2 - prev) * (s.e2 - prev) / (dt * dt);
    plain_rate2 += (e - prev_plain) * (e - prev_plain) / (dt * dt);
  }
  const double std = std::sqrt(sum2 / n), rate = std::sqrt(rate2 / n),
               plain_rate = std::sqrt(plain_rate2 / n);
  std::printf("smoothed GM: std %.4f m (want %.2f), rate rms %.4f m/s (first-order GM: %.4f m/s)\n",
              std, sigma, rate, plain_rate);
  EXPECT_NEAR(std, sigma, 0.05 * sigma);
  EXPECT_LT(rate, 0.2);               // ~ sigma / sqrt(tau tau_s) = 0.12 m/s
  EXPECT_GT(plain_rate, 5.0 * rate);  // the unsmoothed error would shake the controller
}

TEST(GaussMarkov, ZeroSigmaIsOff) {
  RandomStream rng(1);
  const SmoothGaussMarkovModel m = MakeSmoothGaussMarkov(0.0, 30.0, 5.0, 0.1);
  SmoothGaussMarkovState s;
  SmoothGaussMarkovInit(m, s, rng);
  EXPECT_EQ(SmoothGaussMarkovStep(m, s, rng), 0.0);
}

}  // namespace
}  // namespace swarmsim::engine
