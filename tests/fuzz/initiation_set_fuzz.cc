// libFuzzer harness: the initiation-set reader (initiation_set.sbis). As for checkpoints, the
// trailing CRC-32 of each input is rewritten so mutations reach the parser behind the checksum.
// Any input must be read or throw InputError; anything else is a bug.
#include <cstdint>
#include <cstring>
#include <string>

#include "common/error.h"
#include "hrl/initiation_set.h"
#include "rl/checkpoint.h"
#include "tasks/registry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.size() >= 4) {
    const uint32_t crc = sb::rl::Crc32(std::string_view(bytes).substr(0, bytes.size() - 4));
    std::memcpy(&bytes[bytes.size() - 4], &crc, 4);
  }
  static const sb::env::EnvSpec forward = sb::tasks::FindTask("walker-forward").spec({});
  try {
    const sb::hrl::InitiationSet set = sb::hrl::ParseInitiationSet("fuzz.sbis", bytes);
    sb::hrl::CheckInitiationSetMatches("fuzz.sbis", set, forward);
  } catch (const sb::InputError&) {
  }
  return 0;
}
