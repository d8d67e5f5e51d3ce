// The output folder's lock: one run at a time, and gone when the run ends.
#include "swarmsim/cli/run_lock.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <optional>

#include "scratch_dir.h"

namespace swarmsim::cli {
namespace {

using RunLockTest = ScratchDirTest;

TEST_F(RunLockTest, ASecondLockOnTheFolderIsRefusedWithThePidOfTheFirst) {
  std::optional<RunLock> first;
  first.emplace(dir_.string());
  EXPECT_TRUE(std::filesystem::exists(dir_ / ".lock"));
  try {
    RunLock second(dir_.string());
    FAIL() << "the folder was locked twice";
  } catch (const FolderInUse& e) {
    EXPECT_EQ(std::string(e.what()), dir_.string() + " is in use by a running run (pid " +
                                         std::to_string(::getpid()) + ")");
  }
  first.reset();
  EXPECT_FALSE(std::filesystem::exists(dir_ / ".lock"));
  RunLock again(dir_.string());  // free once the first run has ended
}

}  // namespace
}  // namespace swarmsim::cli
