// The progress display: what a user sees while a run goes, on a terminal and in a log.
#include "swarmsim/cli/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace swarmsim::cli {
namespace {

constexpr TimeNs kMinute = 60'000'000'000;

TEST(Progress, ShowsSimTimeShareRealTimeFactorAndEta) {
  // 15 s of 60 s after 1.5 s of wall time: 10x real time, 45 s of sim time left = 4.5 s.
  EXPECT_EQ(FormatProgress(15'000'000'000, kMinute, 1.5),
            "  sim     15.0 s / 60.0 s   25%      10.0x real time   ETA    4.5 s ");
}

TEST(Progress, NoRateOrEtaBeforeOneSecondOfWallTimeAndOnePercentOfTheRun) {
  // The first update of a run: a rate from a few milliseconds would promise any ETA.
  EXPECT_EQ(FormatProgress(10'000'000, 300 * 1'000'000'000LL, 0.004),
            "  sim      0.0 s / 300.0 s    0%        --x real time   ETA     -- s ");
  EXPECT_EQ(FormatProgress(15'000'000'000, kMinute, 0.5),
            "  sim     15.0 s / 60.0 s   25%        --x real time   ETA     -- s ");
}

TEST(Progress, TheEndIsAHundredPercent) {
  EXPECT_EQ(FormatProgress(kMinute, kMinute, 30),
            "  sim     60.0 s / 60.0 s  100%       2.0x real time   ETA    0.0 s ");
}

TEST(Progress, ModesAutoIsTtyOnATerminalAndPlainInALog) {
  EXPECT_EQ(ResolveProgressMode(ProgressMode::kAuto, true), ProgressMode::kTty);
  EXPECT_EQ(ResolveProgressMode(ProgressMode::kAuto, false), ProgressMode::kPlain);
  EXPECT_EQ(ResolveProgressMode(ProgressMode::kNone, true), ProgressMode::kNone);
  EXPECT_EQ(ProgressModeNames().Names(), (std::vector<std::string>{"auto", "tty", "plain", "none"}));
}

// What a Progress in `mode` writes for updates at `ts` of a 300 s run.
std::string Written(ProgressMode mode, const std::vector<TimeNs>& ts) {
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  {
    Progress progress(300 * 1'000'000'000LL, mode, out);
    for (TimeNs t : ts) progress.Update(t);
    progress.Finish();
  }
  std::fclose(out);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
}

TEST(Progress, PlainWritesALinePerTenPercentAndEndsWhereTheRunEnded) {
  // A run that ends early (end_when_done) at 118 s of 300 s: marks at 10, 20 and 30 %,
  // then the last line says where it ended, not "39 %, ETA ...".
  std::vector<TimeNs> ts;
  for (TimeNs t = 0; t <= 118'000'000'000; t += 1'000'000'000) ts.push_back(t);
  const std::string text = Written(ProgressMode::kPlain, ts);
  int lines = 0;
  for (char c : text) lines += c == '\n';
  EXPECT_EQ(lines, 4) << text;
  EXPECT_NE(text.find("swarmsim:  sim     30.0 s / 300.0 s   10%"), std::string::npos) << text;
  EXPECT_NE(text.find("swarmsim:  sim     90.0 s / 300.0 s   30%"), std::string::npos) << text;
  EXPECT_EQ(text.substr(text.rfind("swarmsim:")).rfind("swarmsim:  sim    118.0 s / 300.0 s  ended ", 0), 0u)
      << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
}

TEST(Progress, NoneWritesNothing) {
  EXPECT_EQ(Written(ProgressMode::kNone, {0, 150'000'000'000, 300'000'000'000}), "");
}

TEST(Progress, TtyEndsWithTheEndedLine) {
  const std::string text = Written(ProgressMode::kTty, {0, 150'000'000'000});
  EXPECT_EQ(text.rfind("\r  sim    150.0 s / 300.0 s  ended ", 0), 0u) << text;
  EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace swarmsim::cli
