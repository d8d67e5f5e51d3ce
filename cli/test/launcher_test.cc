// Supervision: starting participant processes, seeing how they end, stopping them.
#include "swarmsim/cli/launcher.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "scratch_dir.h"

namespace swarmsim::cli {
namespace {

namespace fs = std::filesystem;

class LauncherTest : public ScratchDirTest {
 protected:
  ChildSpec Shell(const std::string& name, const std::string& script) const {
    return {name, "/bin/sh", {"-c", script}, (dir_ / (name + ".log")).string()};
  }

  // How `script`, started as child `name` of launcher_, ended (waiting up to 10 s).
  std::optional<ChildExit> ExitOf(const std::string& name, const std::string& script) {
    launcher_.Spawn(Shell(name, script));
    return NextExit(launcher_);
  }

  // The first child that ends, waiting up to 10 s.
  static std::optional<ChildExit> NextExit(Launcher& launcher) {
    for (int i = 0; i < 1000; ++i) {
      if (std::optional<ChildExit> exit = launcher.Reap()) return exit;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return std::nullopt;
  }

  Launcher launcher_;  // the one ExitOf starts children on
};

TEST_F(LauncherTest, AChildThatExitsIsNamedWithItsCode) {
  const std::optional<ChildExit> exit = ExitOf("engine", "echo starting; echo broken >&2; exit 3");
  ASSERT_TRUE(exit);
  EXPECT_EQ(exit->name, "engine");
  EXPECT_EQ(exit->how, "exited with code 3");
  EXPECT_TRUE(launcher_.AllExited());
  // stdout and stderr both land in its log.
  EXPECT_EQ(launcher_.Tail("engine", 15), "  | starting\n  | broken\n");
  EXPECT_EQ(launcher_.Tail("engine", 1), "  | broken\n");
  EXPECT_EQ(launcher_.Tail("nobody", 15), "");
}

TEST_F(LauncherTest, AKilledChildIsNamedWithItsSignal) {
  const std::optional<ChildExit> exit = ExitOf("netsim", "kill -9 $$");
  ASSERT_TRUE(exit);
  EXPECT_EQ(exit->how, "was killed by signal 9 (Killed)");
}

TEST_F(LauncherTest, TerminateAllStopsEveryChild) {
  Launcher launcher;
  launcher.Spawn(Shell("a", "sleep 30"));
  launcher.Spawn(Shell("b", "trap '' TERM; sleep 30"));  // ignores SIGTERM: gets SIGKILL
  EXPECT_FALSE(launcher.AllExited());
  const auto start = std::chrono::steady_clock::now();
  launcher.TerminateAll(200);
  EXPECT_TRUE(launcher.AllExited());
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST_F(LauncherTest, KillStopsOneChild) {
  Launcher launcher;
  launcher.Spawn(Shell("hung", "sleep 30"));
  launcher.Spawn(Shell("fine", "sleep 30"));
  launcher.Kill("hung");
  launcher.Kill("");  // nobody to blame: nothing happens
  EXPECT_FALSE(launcher.AllExited());
  launcher.TerminateAll(200);
}

TEST_F(LauncherTest, AProgramThatIsNotThereIsRefused) {
  Launcher launcher;
  EXPECT_THAT(
      [&] {
        launcher.Spawn({"engine", "/nonexistent/swarmsim-engine", {}, (dir_ / "e.log").string()});
      },
      testing::ThrowsMessage<std::runtime_error>(testing::StrEq(
          "cannot start engine: /nonexistent/swarmsim-engine is not an executable")));
}

}  // namespace
}  // namespace swarmsim::cli
