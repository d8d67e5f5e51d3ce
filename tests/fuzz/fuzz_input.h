// What the fuzz targets share: an input as a file, for the readers that take a path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace swarmsim::fuzz {

/// Writes `size` bytes to the process's scratch file number `slot` (0 or 1; an
/// in-memory file, replaced on every call) and returns its path
/// ("/proc/self/fd/N"), valid until the next call with the same slot.
std::string AsFile(const std::uint8_t* data, std::size_t size, int slot = 0);

/// The input as text.
inline std::string AsText(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace swarmsim::fuzz
