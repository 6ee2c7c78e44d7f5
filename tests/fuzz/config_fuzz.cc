// libFuzzer harness: the TOML-subset config reader (config.toml of skill and HRL runs) and the
// --set list parser. Any input must be read or throw InputError; anything else is a bug.
#include <cstdint>
#include <string>

#include "env/config_parse.h"
#include "fuzz/fuzz_harness.h"
#include "hrl/skill_library.h"

using sb::fuzz::ReadOrRefuse;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ReadOrRefuse([&] { (void)sb::hrl::ParseRunConfig("fuzz.toml", text); });
  ReadOrRefuse([&] {
    for (const sb::env::ConfigOverride& item : sb::env::ParseConfigList(text, "--set")) {
      ReadOrRefuse([&] { (void)sb::env::ParseConfigValue<double>(item); });
      ReadOrRefuse([&] { (void)sb::env::ParseConfigValue<int>(item); });
      ReadOrRefuse([&] { (void)sb::env::ParseConfigValue<bool>(item); });
    }
  });
  return 0;
}
