// The fuzz targets' driver in a build without libFuzzer: runs every input named on the
// command line through LLVMFuzzerTestOneInput once, as the libFuzzer binary does for
// its corpus with -runs=0. Arguments: files, or folders whose files (recursively, in
// name order) are inputs; `--ext=.a,.b` keeps only the folders' files with those
// endings (files named directly always run). Fails when no input was found, and
// aborts (as libFuzzer would report) on whatever the target does not survive.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "swarmsim/core/text.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

bool Kept(const fs::path& file, const std::vector<std::string>& endings) {
  if (endings.empty()) return true;
  const std::string name = file.filename().string();
  return std::any_of(endings.begin(), endings.end(),
                     [&name](const std::string& e) { return name.ends_with(e); });
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> endings;
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.starts_with("--ext=")) {
      endings = arg.size() > 6 ? swarmsim::SplitAt(arg.substr(6), ',') : std::vector<std::string>{};
    } else if (fs::is_directory(arg)) {
      std::vector<fs::path> found;
      for (const auto& entry : fs::recursive_directory_iterator(arg)) {
        if (entry.is_regular_file() && Kept(entry.path(), endings)) found.push_back(entry.path());
      }
      std::sort(found.begin(), found.end());
      inputs.insert(inputs.end(), found.begin(), found.end());
    } else if (fs::exists(arg)) {
      inputs.emplace_back(arg);
    }
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "%s: no inputs\n", argv[0]);
    return 1;
  }
  for (const fs::path& input : inputs) {
    std::ifstream in(input, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in),
                                  std::istreambuf_iterator<char>()};
    std::fprintf(stderr, "%s\n", input.c_str());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::fprintf(stderr, "%zu inputs ran\n", inputs.size());
  return 0;
}
