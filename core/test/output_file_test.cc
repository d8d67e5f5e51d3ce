// Checked output files: a write that fails names the file and the reason, and what was
// written before stays whole.
#include "swarmsim/core/output_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarmsim {
namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(OutputFile, AppendedRecordsReachTheFileOnFlush) {
  const std::string path = ::testing::TempDir() + "/output_file_append.csv";
  AppendFile file(path);
  file.Append("a,b\n");
  EXPECT_EQ(Read(path), "");  // buffered
  file.Flush();
  EXPECT_EQ(Read(path), "a,b\n");
  file.Append("1,2\n");
  file.Close();
  EXPECT_EQ(Read(path), "a,b\n1,2\n");
  std::remove(path.c_str());
}

TEST(OutputFile, AFullDeviceIsReportedWithTheFileAndTheReason) {
  AppendFile full("/dev/full");  // every write: ENOSPC
  full.Append("row\n");
  try {
    full.Flush();
    FAIL() << "the write did not fail";
  } catch (const OutputError& e) {
    EXPECT_STREQ(e.what(), "cannot write /dev/full: No space left on device");
  }
}

TEST(OutputFile, AFolderThatIsGoneIsReportedAndTheOldFileStays) {
  const std::string dir = ::testing::TempDir() + "/output_file_atomic";
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir + "/run.json", "{\"status\": \"running\"}\n");
  WriteFileAtomically(dir + "/run.json", "{\"status\": \"completed\"}\n");
  EXPECT_EQ(Read(dir + "/run.json"), "{\"status\": \"completed\"}\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/run.json.tmp"));
  try {
    WriteFileAtomically(dir + "/gone/run.json", "{}");
    FAIL() << "the write did not fail";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write " + dir + "/gone/run.json: No such file or directory");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmsim
