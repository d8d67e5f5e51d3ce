// The statistics of a multi-seed check on synthetic samples: the summary, Welch's
// p-value against published values, its false-alarm rate and its power.
#include "swarmsim/cli/sample_statistics.h"

#include <gtest/gtest.h>

#include <random>

namespace swarmsim::cli {
namespace {

TEST(SampleStatistics, SummarisesMeanSampleSdAndSize) {
  const SampleSummary s = Summarise({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(s.mean, 5);
  EXPECT_NEAR(s.sd, 2.138089935299395, 1e-12);  // sqrt(32 / 7)
  EXPECT_EQ(s.n, 8);
}

TEST(SampleStatistics, OneValueHasNoSpreadAndNoneHasNothing) {
  const SampleSummary one = Summarise({3.5});
  EXPECT_EQ(one.mean, 3.5);
  EXPECT_EQ(one.sd, 0);
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(Summarise({}).n, 0);
}

TEST(SampleStatistics, AConstantSampleHasExactlyZeroSd) {
  EXPECT_EQ(Summarise({0.1, 0.1, 0.1, 0.1}).sd, 0);
}

TEST(SampleStatistics, WelchMatchesAnIndependentComputation) {
  // t = -2.2255, Welch-Satterthwaite df = 24.525; p by numerical integration of the
  // Student's t density (not Boost): 0.0354845.
  const SampleSummary a = Summarise({19.8, 20.4, 19.6, 17.8, 18.5, 18.9, 18.3, 18.9, 19.5, 22.0});
  const SampleSummary b = Summarise({28.2, 26.6, 20.1, 23.3, 25.2, 22.1, 17.7, 27.6, 20.6, 13.7,
                                     23.2, 17.5, 20.6, 18.0, 23.9, 21.6, 24.3, 20.4, 23.9, 13.3});
  EXPECT_NEAR(WelchPValue(a, b), 0.0354845, 1e-6);
  EXPECT_DOUBLE_EQ(WelchPValue(a, b), WelchPValue(b, a));
}

TEST(SampleStatistics, WelchWithOneConstantSideIsTheOneSampleTest) {
  // Against a constant 10: t = (10.5 - 10) / (1 / sqrt(4)) = 1 on 3 degrees of freedom;
  // the t(3) distribution in closed form gives p = 1 - 2 (x / (1 + x²) + atan x) / pi with
  // x = 1 / sqrt(3): 0.3910022.
  const SampleSummary varying{10.5, 1, 4}, constant{10, 0, 6};
  EXPECT_NEAR(WelchPValue(varying, constant), 0.3910022, 1e-6);
}

TEST(SampleStatistics, FisherMatchesTheLadyTastingTea) {
  // Fisher's tea tasting: 3 of 4 cups right, 1 of 4 wrong taken for right: p = 34 / 70.
  EXPECT_NEAR(FisherPValue(3, 4, 1, 4), 34.0 / 70, 1e-12);
  // Reported by every one of 8 runs, by none of 8 others: p = 2 / C(16, 8).
  EXPECT_NEAR(FisherPValue(8, 8, 0, 8), 2.0 / 12870, 1e-15);
  // ... of 4 and 4: 2 / C(8, 4), not rare enough to tell at 1 %.
  EXPECT_NEAR(FisherPValue(4, 4, 0, 4), 2.0 / 70, 1e-15);
  EXPECT_DOUBLE_EQ(FisherPValue(2, 4, 2, 4), 1.0);
}

// Draws `trials` pairs of samples of size `n` from normal distributions whose means
// differ by `shift` sd; the fraction the test rejects at level `alpha`.
double RejectionRate(int trials, int n, double shift, double alpha) {
  std::mt19937_64 random(12345);
  std::normal_distribution<double> noise(0, 1);
  int rejected = 0;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> a(n), b(n);
    for (double& v : a) v = noise(random);
    for (double& v : b) v = shift + noise(random);
    rejected += WelchPValue(Summarise(a), Summarise(b)) < alpha;
  }
  return static_cast<double>(rejected) / trials;
}

TEST(SampleStatistics, WelchRejectsEqualMeansAtItsLevel) {
  // 20000 trials at level 0.05: the rate is within 3 standard errors (0.0046) of 0.05.
  EXPECT_NEAR(RejectionRate(20000, 8, 0, 0.05), 0.05, 0.0046);
}

TEST(SampleStatistics, WelchFindsAShiftOfFourSdInEightSeeds) {
  // 8 seeds a side, means 4 sd apart, level 0.01 / 40 (a Bonferroni family of 40).
  EXPECT_GT(RejectionRate(2000, 8, 4, 0.01 / 40), 0.95);
}

}  // namespace
}  // namespace swarmsim::cli
