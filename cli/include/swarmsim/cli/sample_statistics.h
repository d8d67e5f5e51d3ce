// The statistics of a multi-seed check (docs/check.md): a metric's sample over seeds
// summarised as mean, standard deviation and size; Welch's two-sample t-test of two
// such samples (the Student's t distribution from Boost.Math); and Fisher's exact test
// of how often two sets of runs report a metric at all (the hypergeometric distribution
// from Boost.Math).
#pragma once

#include <vector>

namespace swarmsim::cli {

/// Mean, sample standard deviation and size of a sample.
struct SampleSummary {
  double mean = 0;  ///< arithmetic mean (0 for an empty sample)
  double sd = 0;    ///< sample standard deviation, n - 1 in the denominator (0 for n < 2)
  int n = 0;        ///< number of values
};

/// The summary of `values`.
SampleSummary Summarise(const std::vector<double>& values);

/// The two-sided p-value of Welch's t-test that samples `a` and `b` come from
/// distributions with the same mean: t = (mean_a - mean_b) / sqrt(sd_a²/n_a + sd_b²/n_b)
/// with the Welch–Satterthwaite degrees of freedom. Needs n >= 2 on both sides and at
/// least one positive sd (aborts otherwise).
double WelchPValue(const SampleSummary& a, const SampleSummary& b);

/// The two-sided p-value of Fisher's exact test that something seen in `seen_a` of
/// `runs_a` runs and in `seen_b` of `runs_b` runs is as likely in both: given
/// seen_a + seen_b sightings in all, the probability of a split between the two no more
/// likely than the one seen. Needs 0 <= seen <= runs and runs >= 1 on both sides.
double FisherPValue(int seen_a, int runs_a, int seen_b, int runs_b);

}  // namespace swarmsim::cli
