#pragma once
// What the libFuzzer harnesses share: the rule that any input is read or refused with an
// InputError (anything else escaping is a bug, and libFuzzer reports it), and the CRC fix-up of
// the formats that end in a CRC-32.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "common/error.h"
#include "rl/checkpoint.h"

namespace sb::fuzz {

// Runs f; an InputError is the reader refusing the input, which is allowed.
template <class F>
void ReadOrRefuse(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

// The input with its trailing CRC-32 rewritten to match (little-endian, as the formats): else
// nearly every mutation would stop at the checksum and the parser behind it go unexplored.
inline std::string WithValidCrc(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.size() >= 4) {
    const uint32_t crc = rl::Crc32(std::string_view(bytes).substr(0, bytes.size() - 4));
    std::memcpy(&bytes[bytes.size() - 4], &crc, 4);
  }
  return bytes;
}

}  // namespace sb::fuzz
