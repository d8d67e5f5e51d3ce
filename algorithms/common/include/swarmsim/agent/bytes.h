// The byte layout of the modules' radio messages: values written one after the
// other in their in-memory representation (little-endian on every machine
// swarmsim builds for), without padding, and read back in the same order. Each
// protocol's *_messages.cc lists its fields; these two classes do the copying.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace swarmsim::agent {

/// Builds a payload by appending values.
class ByteWriter {
 public:
  /// An empty payload with room for `capacity` bytes.
  explicit ByteWriter(std::size_t capacity = 0) { bytes_.reserve(capacity); }

  /// Appends the sizeof(T) bytes of `value`.
  template <class T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof value);
  }

  /// The payload written so far; the writer is left empty.
  std::vector<std::uint8_t> Take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Reads the values of a payload back in order; every read checks that the bytes are there.
class ByteReader {
 public:
  /// Reads `bytes` (not owned: it must outlive the reader) from its first byte.
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  /// Reads the next sizeof(T) bytes into `*value`; false, and nothing read, when fewer remain.
  template <class T>
  bool Get(T* value) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (bytes_.size() - pos_ < sizeof(T)) return false;
    std::memcpy(value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }

  /// True once every byte has been read.
  bool AtEnd() const { return pos_ == bytes_.size(); }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;  // bytes read so far
};

}  // namespace swarmsim::agent
