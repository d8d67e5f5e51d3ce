// First-order Gauss-Markov process, exactly discretised for a fixed step:
//   e_{k+1} = a e_k + sigma sqrt(1 - a^2) n_k,  a = exp(-dt / tau),  n_k ~ N(0,1)
// so the stationary standard deviation is sigma for any dt.
#pragma once

#include <algorithm>
#include <cmath>

#include "swarmsim/core/random.h"

namespace swarmsim::engine {

struct GaussMarkovModel {
  double a = 0.0;      // per-step correlation
  double gain = 0.0;   // sigma sqrt(1 - a^2)
  double sigma = 0.0;  // stationary std (0 = process off)
};

inline GaussMarkovModel MakeGaussMarkov(double sigma, double tau_s, double dt_s) {
  GaussMarkovModel m;
  m.sigma = sigma;
  m.a = tau_s > 0.0 ? std::exp(-dt_s / tau_s) : 0.0;
  m.gain = sigma * std::sqrt(1.0 - m.a * m.a);
  return m;
}

// Initial draw from the stationary distribution.
inline double GaussMarkovInit(const GaussMarkovModel& m, RandomStream& rng) {
  return m.sigma > 0.0 ? m.sigma * rng.Normal() : 0.0;
}

// One step.
inline double GaussMarkovStep(const GaussMarkovModel& m, double e, RandomStream& rng) {
  return m.sigma > 0.0 ? m.a * e + m.gain * rng.Normal() : 0.0;
}

// A Gauss-Markov error smoothed by a second first-order stage (the low-pass an
// EKF puts on GNSS/baro errors), so the error has a bounded rate:
//   e1_{k+1} = a1 e1_k + g1 n_k           (GM, time constant tau)
//   e2_{k+1} = a2 e2_k + (1 - a2) e1_k    (smoothing, time constant tau_s)
// The output e2 has stationary std exactly sigma: for an AR(1) input filtered
// by an AR(1), Var(e2) = b^2 Var(e1) (1 + a1 a2) / ((1 - a2^2)(1 - a1 a2)), b = 1 - a2.
struct SmoothGaussMarkovModel {
  double a1 = 0.0, g1 = 0.0, s1 = 0.0;  // GM stage and its stationary std
  double a2 = 0.0, b = 1.0;             // smoothing stage
  double sigma = 0.0;                   // output stationary std (0 = off)
  double rho = 0.0;                     // stationary correlation of e1 and e2 (for the first draw)
};

struct SmoothGaussMarkovState {
  double e1 = 0.0;  // GM stage
  double e2 = 0.0;  // output
};

inline SmoothGaussMarkovModel MakeSmoothGaussMarkov(double sigma, double tau_s, double tau_smooth_s,
                                                    double dt_s) {
  SmoothGaussMarkovModel m;
  m.sigma = sigma;
  m.a1 = tau_s > 0.0 ? std::exp(-dt_s / tau_s) : 0.0;
  m.a2 = tau_smooth_s > 0.0 ? std::exp(-dt_s / tau_smooth_s) : 0.0;
  m.b = 1.0 - m.a2;
  const double gain2 =
      m.b * m.b * (1.0 + m.a1 * m.a2) / ((1.0 - m.a2 * m.a2) * (1.0 - m.a1 * m.a2));
  m.s1 = sigma / std::sqrt(gain2);
  m.g1 = m.s1 * std::sqrt(1.0 - m.a1 * m.a1);
  m.rho = sigma > 0.0 ? m.b * m.s1 * m.a1 / ((1.0 - m.a1 * m.a2) * sigma) : 0.0;
  return m;
}

// First draw from the joint stationary distribution of (e1, e2).
inline void SmoothGaussMarkovInit(const SmoothGaussMarkovModel& m, SmoothGaussMarkovState& s,
                                  RandomStream& rng) {
  if (m.sigma <= 0.0) {
    s = {};
    return;
  }
  const double n1 = rng.Normal(), n2 = rng.Normal();
  s.e1 = m.s1 * n1;
  s.e2 = m.sigma * (m.rho * n1 + std::sqrt(std::max(0.0, 1.0 - m.rho * m.rho)) * n2);
}

// One step; returns the new output.
inline double SmoothGaussMarkovStep(const SmoothGaussMarkovModel& m, SmoothGaussMarkovState& s,
                                    RandomStream& rng) {
  if (m.sigma <= 0.0) return 0.0;
  s.e2 = m.a2 * s.e2 + m.b * s.e1;
  s.e1 = m.a1 * s.e1 + m.g1 * rng.Normal();
  return s.e2;
}

}  // namespace swarmsim::engine
