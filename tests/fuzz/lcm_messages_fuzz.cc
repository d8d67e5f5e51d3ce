// Fuzz target: the LCM decoders of every message type (interface/lcmtypes), through
// cosim::DecodeAs as the participants call them. The first byte picks the type; the rest
// follows the type's fingerprint, so that the fuzzer reaches the fields. A decode may
// fail, never crash; a decoded message must encode again.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "fuzz_lcmtypes.h"  // SWARMSIM_FUZZ_LCM_TYPES(X): X(type) for every type
#include "swarmsim/cosim/message.h"

namespace {

template <class T>
void Decode(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(8 + size);
  const std::int64_t hash = T::getHash();
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<std::uint8_t>(hash >> (56 - 8 * i));
  std::copy(data, data + size, bytes.begin() + 8);
  T value;
  if (!swarmsim::cosim::DecodeAs(std::span<const std::uint8_t>(bytes), &value)) return;
  std::vector<std::uint8_t> again(static_cast<std::size_t>(value.getEncodedSize()));
  if (value.encode(again.data(), 0, static_cast<int>(again.size())) < 0) std::abort();
}

using Decoder = void (*)(const std::uint8_t*, std::size_t);
#define SWARMSIM_FUZZ_DECODER(type) &Decode<swarmsim::type>,
constexpr Decoder kDecoders[] = {SWARMSIM_FUZZ_LCM_TYPES(SWARMSIM_FUZZ_DECODER)};
#undef SWARMSIM_FUZZ_DECODER

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  kDecoders[data[0] % std::size(kDecoders)](data + 1, size - 1);
  return 0;
}
