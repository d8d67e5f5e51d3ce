#include "swarmsim/core/check.h"

#include <gtest/gtest.h>

namespace {

int Demanding(int x) {
  SWARMSIM_DEMAND(x > 0);
  return x;
}

int Throwing(int x) {
  SWARMSIM_THROW_UNLESS(x > 0, "x: " + std::to_string(x) + " must be > 0");
  return x;
}

TEST(Checks, DemandAbortsWithTheLocationAndCondition) {
  EXPECT_EQ(Demanding(3), 3);
  EXPECT_DEATH(Demanding(-1), "check_test.cc:[0-9]+: condition failed: x > 0");
}

TEST(Checks, DemandMsgAddsTheDetail) {
  EXPECT_DEATH(SWARMSIM_DEMAND_MSG(1 == 2, "one is not " + std::to_string(2)),
               "condition failed: 1 == 2: one is not 2");
}

TEST(Checks, ThrowUnlessThrowsInvalidArgumentWithTheMessage) {
  EXPECT_EQ(Throwing(1), 1);
  try {
    Throwing(-4);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "x: -4 must be > 0");
  }
}

}  // namespace
