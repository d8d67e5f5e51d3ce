// A received data message: its short channel, its envelope and its bytes.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmsim/cosim_header_t.hpp"

namespace swarmsim::cosim {

/// Decodes LCM type T from `data` into `value`; false if the bytes are not a well-formed T
/// (LCM's generated decoders throw std::length_error on a string whose length field is 0
/// or negative: a malformed T too).
template <class T>
bool DecodeAs(std::span<const std::uint8_t> data, T* value) {
  try {
    return value->decode(data.data(), 0, static_cast<int>(data.size())) >= 0;
  } catch (const std::length_error&) {
    return false;
  }
}

/// One data message as it travels between participants.
struct Message {
  std::string channel;              ///< short channel name (without the run prefix)
  cosim_header_t header;            ///< envelope decoded from the bytes
  std::vector<std::uint8_t> bytes;  ///< the whole LCM-encoded message (fingerprint first)

  /// Decodes the message as LCM type T; throws std::runtime_error if it is not a T.
  template <class T>
  T Decode() const {
    T value;
    if (!DecodeAs(std::span<const std::uint8_t>(bytes), &value)) {
      throw std::runtime_error("message on " + channel + " is not a " + T::getTypeName());
    }
    return value;
  }

  /// Decode() into `value`, reusing its storage (a long-lived value then stops
  /// allocating once its vectors have grown to size).
  template <class T>
  void DecodeInto(T* value) const {
    if (!DecodeAs(std::span<const std::uint8_t>(bytes), value)) {
      throw std::runtime_error("message on " + channel + " is not a " + T::getTypeName());
    }
  }
};

/// Reads the envelope of an encoded data message (every data type starts with a
/// cosim_header_t right after the 8-byte fingerprint). False if too short.
bool DecodeHeader(const std::uint8_t* data, std::size_t size, cosim_header_t* header);

/// Orders messages as inputs are consumed: by (t_ns, sender, seq), never by arrival.
inline bool InputOrder(const Message& a, const Message& b) {
  if (a.header.t_ns != b.header.t_ns) return a.header.t_ns < b.header.t_ns;
  if (a.header.sender != b.header.sender) return a.header.sender < b.header.sender;
  return a.header.seq < b.header.seq;
}

}  // namespace swarmsim::cosim
