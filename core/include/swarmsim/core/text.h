// Small text helpers shared by the command line, the scenario loader and the file readers.
#pragma once

#include <algorithm>
#include <cstddef>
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

/// At most 24 characters of `text` from a file, anything but printable ASCII as '?',
/// "..." when cut: what an error message may quote of a file.
inline std::string Excerpt(std::string_view text) {
  constexpr std::size_t kMax = 24;
  std::string out;
  for (std::size_t i = 0; i < std::min(text.size(), kMax); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
  }
  if (text.size() > kMax) out += "...";
  return out;
}

/// True if `key`, a key read from a file, may stand as it is as the KEY of a
/// "FILE:LINE: KEY: problem" message: 1 to 64 printable ASCII characters, no ':'.
/// Other keys are quoted in the problem instead, as an Excerpt.
inline bool IsPlainKey(std::string_view key) {
  constexpr std::size_t kMax = 64;
  return !key.empty() && key.size() <= kMax && std::all_of(key.begin(), key.end(), [](char c) {
    return c >= 0x20 && c < 0x7f && c != ':';
  });
}

}  // namespace swarmsim
