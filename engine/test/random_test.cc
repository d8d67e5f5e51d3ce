// Deterministic random streams.
#include "swarmsim/engine/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmsim::engine {
namespace {

TEST(Random, SplitMix64MatchesTheReferenceSequence) {
  std::uint64_t state = 0;
  EXPECT_EQ(SplitMix64Next(state), 0xe220a8397b1dcdafULL);  // splitmix64 reference, seed 0
  EXPECT_EQ(SplitMix64Next(state), 0x6e789e6aa1b965f4ULL);
}

TEST(Random, StreamsAreReproducibleAndIndependent) {
  Rng a(StreamSeed(42, StreamId::kWind, 3)), b(StreamSeed(42, StreamId::kWind, 3));
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.NextU64(), b.NextU64());
  EXPECT_NE(StreamSeed(42, StreamId::kWind, 3), StreamSeed(42, StreamId::kWind, 4));
  EXPECT_NE(StreamSeed(42, StreamId::kWind, 3), StreamSeed(42, StreamId::kGnss, 3));
  EXPECT_NE(StreamSeed(42, StreamId::kWind, 3), StreamSeed(43, StreamId::kWind, 3));
}

TEST(Random, NormalHasUnitVarianceAndUniformIsInRange) {
  Rng r(7);
  double sum = 0, sum2 = 0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  for (int i = 0; i < 10000; ++i) {
    const double u = r.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace swarmsim::engine
