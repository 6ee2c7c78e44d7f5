// libFuzzer harness: the initiation-set reader (initiation_set.sbis). As for checkpoints, the
// trailing CRC-32 of each input is rewritten so mutations reach the parser behind the checksum.
// Any input must be read or throw InputError; anything else is a bug.
#include <cstdint>
#include <string>

#include "fuzz/fuzz_harness.h"
#include "hrl/initiation_set.h"
#include "tasks/registry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes = sb::fuzz::WithValidCrc(data, size);
  static const sb::env::EnvSpec forward = sb::tasks::FindTask("walker-forward").spec({});
  sb::fuzz::ReadOrRefuse([&] {
    const sb::hrl::InitiationSet set = sb::hrl::ParseInitiationSet("fuzz.sbis", bytes);
    sb::hrl::CheckInitiationSetMatches("fuzz.sbis", set, forward);
  });
  return 0;
}
