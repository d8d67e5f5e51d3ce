// First-order Gauss-Markov process, exactly discretised for a fixed step:
//   e_{k+1} = a e_k + sigma sqrt(1 - a^2) n_k,  a = exp(-dt / tau),  n_k ~ N(0,1)
// so the stationary standard deviation is sigma for any dt.
#pragma once

#include <cmath>

#include "swarmsim/engine/random.h"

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
inline double GaussMarkovInit(const GaussMarkovModel& m, Rng& rng) {
  return m.sigma > 0.0 ? m.sigma * rng.Normal() : 0.0;
}

// One step.
inline double GaussMarkovStep(const GaussMarkovModel& m, double e, Rng& rng) {
  return m.sigma > 0.0 ? m.a * e + m.gain * rng.Normal() : 0.0;
}

}  // namespace swarmsim::engine
