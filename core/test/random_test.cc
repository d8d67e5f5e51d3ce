#include "swarmsim/core/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace swarmsim {
namespace {

enum class Purpose : std::uint32_t { kA = 1, kB = 2 };

TEST(RandomStream, SameKeySameSequence) {
  RandomStream a(42, StreamComponent::kEngine, Purpose::kA, 7);
  RandomStream b(42, StreamComponent::kEngine, Purpose::kA, 7);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.NextU64(), b.NextU64());
}

TEST(RandomStream, EveryKeyPartMakesAnotherStream) {
  const std::uint64_t base = RandomStream::Key(42, StreamComponent::kEngine, 1, 7, 0);
  std::set<std::uint64_t> keys = {
      base,
      RandomStream::Key(43, StreamComponent::kEngine, 1, 7, 0),
      RandomStream::Key(42, StreamComponent::kNetsim, 1, 7, 0),
      RandomStream::Key(42, StreamComponent::kEngine, 2, 7, 0),
      RandomStream::Key(42, StreamComponent::kEngine, 1, 8, 0),
      RandomStream::Key(42, StreamComponent::kEngine, 1, 7, 1),
      // Swapping entity and counter is another stream too.
      RandomStream::Key(42, StreamComponent::kEngine, 1, 0, 7),
  };
  EXPECT_EQ(keys.size(), 7u);
}

// The derivation is documented in random.h and part of every result: pin it.
TEST(RandomStream, DerivationIsPinned) {
  EXPECT_EQ(Mix64(0), 0xe220a8397b1dcdafULL);  // the SplitMix64 reference's first output
  RandomStream s(RandomStream::Key(1, StreamComponent::kEngine, 1, 0, 0));
  const std::uint64_t first = s.NextU64();
  RandomStream again(1, StreamComponent::kEngine, Purpose::kA);
  EXPECT_EQ(again.NextU64(), first);
}

TEST(RandomStream, UniformIsInUnitIntervalWithTheRightMean) {
  RandomStream s(5, StreamComponent::kNetsim, Purpose::kA);
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = s.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
}

TEST(RandomStream, UniformIntCoversTheRangeEvenly) {
  RandomStream s(5, StreamComponent::kNetsim, Purpose::kB);
  int counts[7] = {};
  for (int i = 0; i < 70000; ++i) ++counts[s.UniformInt(7)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
  EXPECT_EQ(s.UniformInt(1), 0u);
}

TEST(RandomStream, UniformIntOfZeroIsAnInvariantViolation) {
  RandomStream s(5, StreamComponent::kNetsim, Purpose::kB);
  EXPECT_DEATH(s.UniformInt(0), "n >= 1");
}

TEST(RandomStream, NormalHasUnitVarianceAndUsesBothValuesOfAPair) {
  RandomStream s(9, StreamComponent::kEngine, Purpose::kA);
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = s.Normal();
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sq / n, 1.0, 0.01);
  // A copy continues the same sequence, spare included.
  RandomStream a(9, StreamComponent::kEngine, Purpose::kA);
  a.Normal();
  RandomStream b = a;
  EXPECT_EQ(a.Normal(), b.Normal());
  EXPECT_EQ(a.Normal(), b.Normal());
}

TEST(RandomStream, GammaAndExponentialMeans) {
  RandomStream s(11, StreamComponent::kNetsim, Purpose::kA);
  for (double shape : {0.75, 1.5, 3.0}) {
    double sum = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) sum += s.Gamma(shape);
    EXPECT_NEAR(sum / n, shape, 0.02 * shape) << shape;
  }
  double sum = 0;
  for (int i = 0; i < 100000; ++i) sum += s.Exponential(2.5);
  EXPECT_NEAR(sum / 100000, 2.5, 0.05);
}

}  // namespace
}  // namespace swarmsim
