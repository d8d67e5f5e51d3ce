// A test fixture with an empty folder of its own, removed after the test.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace swarmsim::cli {

/// Gives each test an empty folder `dir_` under the system's temporary folder, named
/// after the test suite and the test, created before the test and removed after it.
class ScratchDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("swarmsim_" + std::string(test->test_suite_name()) + "_" + test->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_;  ///< this test's folder (empty at the start)
};

}  // namespace swarmsim::cli
