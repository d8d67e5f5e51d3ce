// Tolerances: what passes against a baseline, and what a new metric gets by its kind.
#include "swarmsim/cli/tolerance.h"

#include <gtest/gtest.h>

namespace swarmsim::cli {
namespace {

using scenario::MetricKind;

TEST(Tolerance, PassesWithinTheLargerOfAbsoluteAndRelative) {
  const Tolerance t{.abs = 0.5, .rel = 0.01};
  EXPECT_DOUBLE_EQ(t.Bound(10), 0.5);    // 1 % of 10 = 0.1 < 0.5
  EXPECT_DOUBLE_EQ(t.Bound(-200), 2.0);  // 1 % of |-200| = 2 > 0.5
  EXPECT_TRUE(t.Allows(10, 10.5));
  EXPECT_FALSE(t.Allows(10, 10.51));
  EXPECT_TRUE(t.Allows(-200, -198));
  EXPECT_FALSE(t.Allows(-200, -197.9));
}

TEST(Tolerance, AnAbsentPartCountsAsZero) {
  EXPECT_TRUE((Tolerance{.abs = 0}).Allows(4, 4));
  EXPECT_FALSE((Tolerance{.abs = 0}).Allows(4, 5));
  EXPECT_FALSE((Tolerance{.rel = 0.01}).Allows(0, 1e-12));
}

TEST(Tolerance, DefaultsByKind) {
  const double step_s = 0.01;
  const Tolerance count = DefaultTolerance({.kind = MetricKind::kCount}, 7, step_s);
  EXPECT_EQ(count.abs, 0.0);
  EXPECT_FALSE(count.rel);
  const Tolerance rate = DefaultTolerance({.kind = MetricKind::kRate}, 0.9, step_s);
  EXPECT_EQ(rate.rel, kRateTolerance);
  EXPECT_FALSE(rate.abs);
  const Tolerance value = DefaultTolerance({.kind = MetricKind::kValue}, 12.5, step_s);
  EXPECT_EQ(value.rel, kValueTolerance);
}

TEST(Tolerance, ATimeMayMoveOneStepInItsOwnUnit) {
  EXPECT_EQ(DefaultTolerance({.kind = MetricKind::kTime}, 31.4, 0.01).abs, 0.01);
  EXPECT_EQ(DefaultTolerance({.kind = MetricKind::kTime, .units_per_s = 1e3}, 250, 0.01).abs, 10.0);
  EXPECT_EQ(DefaultTolerance({.kind = MetricKind::kTime}, 0, 0.01).abs, 0.01);  // e.g. no wait
}

TEST(Tolerance, ATimeBelowOneStepIsRelative) {
  // netsim.mean_delay_ms, 0.16 ms in a 10 ms step: a mean of sub-step delays.
  const Tolerance t = DefaultTolerance({.kind = MetricKind::kTime, .units_per_s = 1e3}, 0.16, 0.01);
  EXPECT_FALSE(t.abs);
  EXPECT_EQ(t.rel, kRateTolerance);
}

}  // namespace
}  // namespace swarmsim::cli
