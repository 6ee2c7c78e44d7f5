// libFuzzer harness: the TOML-subset config reader (config.toml of skill and HRL runs) and the
// --set list parser. Any input must be read or throw InputError; anything else is a bug.
#include <cstdint>
#include <string>

#include "common/error.h"
#include "env/config_parse.h"
#include "hrl/skill_library.h"

namespace {

template <class F>
void Expect(F&& f) {
  try {
    f();
  } catch (const sb::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Expect([&] { (void)sb::hrl::ParseRunConfig("fuzz.toml", text); });
  Expect([&] {
    for (const sb::env::ConfigOverride& item : sb::env::ParseConfigList(text, "--set")) {
      Expect([&] { (void)sb::env::ParseConfigValue<double>(item); });
      Expect([&] { (void)sb::env::ParseConfigValue<int>(item); });
      Expect([&] { (void)sb::env::ParseConfigValue<bool>(item); });
    }
  });
  return 0;
}
