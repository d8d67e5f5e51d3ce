#include "swarmsim/cli/sample_statistics.h"

#include <algorithm>
#include <boost/math/distributions/hypergeometric.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/statistics/univariate_statistics.hpp>
#include <cmath>

#include "swarmsim/core/check.h"

namespace swarmsim::cli {

SampleSummary Summarise(const std::vector<double>& values) {
  SampleSummary s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  if (s.n == 1) {
    s.mean = values[0];
    return s;
  }
  const auto [mean, variance] = boost::math::statistics::mean_and_sample_variance(values);
  s.mean = mean;
  s.sd = std::sqrt(variance);
  return s;
}

// Boost 1.74 (Debian 12) has the one-sample t-test only; the Welch statistic and its
// degrees of freedom are these two lines, the distribution is Boost's.
double WelchPValue(const SampleSummary& a, const SampleSummary& b) {
  SWARMSIM_DEMAND(a.n >= 2 && b.n >= 2 && (a.sd > 0 || b.sd > 0));
  const double va = a.sd * a.sd / a.n, vb = b.sd * b.sd / b.n;
  const double t = (a.mean - b.mean) / std::sqrt(va + vb);
  const double df = (va + vb) * (va + vb) / (va * va / (a.n - 1) + vb * vb / (b.n - 1));
  const boost::math::students_t distribution(df);
  return 2 * boost::math::cdf(boost::math::complement(distribution, std::abs(t)));
}

double FisherPValue(int seen_a, int runs_a, int seen_b, int runs_b) {
  SWARMSIM_DEMAND(runs_a >= 1 && runs_b >= 1 && seen_a >= 0 && seen_a <= runs_a && seen_b >= 0 &&
                  seen_b <= runs_b);
  // How many of the sightings fall among the runs of a, drawn without replacement.
  const boost::math::hypergeometric_distribution<double> split(
      static_cast<unsigned>(seen_a + seen_b), static_cast<unsigned>(runs_a),
      static_cast<unsigned>(runs_a + runs_b));
  const double observed = boost::math::pdf(split, static_cast<unsigned>(seen_a));
  const auto [first, last] = boost::math::range(split);
  double p = 0;
  for (unsigned k = first; k <= last; ++k) {
    const double q = boost::math::pdf(split, k);
    if (q <= observed * (1 + 1e-9)) p += q;
  }
  return std::min(p, 1.0);
}

}  // namespace swarmsim::cli
