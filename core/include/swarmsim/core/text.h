// Small text helpers shared by the command line and the scenario loader.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace swarmsim {

/// The pieces of `text` between the `separator`s, in order, empty ones included
/// ("a,,b" -> {"a", "", "b"}; "" -> {""}).
inline std::vector<std::string> SplitAt(std::string_view text, char separator) {
  std::vector<std::string> pieces;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(separator, begin);
    pieces.emplace_back(text.substr(begin, end == std::string_view::npos ? end : end - begin));
    if (end == std::string_view::npos) return pieces;
    begin = end + 1;
  }
}

/// `text` without the spaces at its start and end.
inline std::string TrimSpaces(std::string_view text) {
  const std::size_t first = text.find_first_not_of(' ');
  if (first == std::string_view::npos) return "";
  return std::string(text.substr(first, text.find_last_not_of(' ') + 1 - first));
}

}  // namespace swarmsim
