// The progress line: what a user sees while a run goes.
#include "swarmsim/cli/progress.h"

#include <gtest/gtest.h>

namespace swarmsim::cli {
namespace {

TEST(Progress, ShowsSimTimeShareRealTimeFactorAndEta) {
  // 15 s of 60 s after 0.5 s of wall time: 30x real time, 45 s of sim time left = 1.5 s.
  EXPECT_EQ(FormatProgress(15'000'000'000, 60'000'000'000, 0.5),
            "  sim     15.0 s / 60.0 s   25%      30.0x real time   ETA    1.5 s ");
}

TEST(Progress, BeforeAnyWallTimeTheRatesAreZero) {
  EXPECT_EQ(FormatProgress(0, 60'000'000'000, 0),
            "  sim      0.0 s / 60.0 s    0%       0.0x real time   ETA    0.0 s ");
}

TEST(Progress, TheEndIsAHundredPercent) {
  EXPECT_EQ(FormatProgress(60'000'000'000, 60'000'000'000, 30),
            "  sim     60.0 s / 60.0 s  100%       2.0x real time   ETA    0.0 s ");
}

}  // namespace
}  // namespace swarmsim::cli
