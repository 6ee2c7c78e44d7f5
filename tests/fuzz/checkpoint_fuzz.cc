// libFuzzer harness: the checkpoint reader and what reads skill (rl-trainer) and HRL checkpoints.
// The harness rewrites the trailing CRC-32 of each input, or nearly every mutation would stop at
// the checksum and the record parser behind it would go unexplored. Any input must be read or
// throw InputError; anything else is a bug.
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "common/error.h"
#include "hrl/hrl_trainer.h"
#include "rl/checkpoint.h"
#include "rl/trainer.h"
#include "tasks/registry.h"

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
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.size() >= 4) {
    const uint32_t crc = sb::rl::Crc32(std::string_view(bytes).substr(0, bytes.size() - 4));
    std::memcpy(&bytes[bytes.size() - 4], &crc, 4);  // little-endian, as the format
  }
  Expect([&] {
    const sb::rl::CheckpointReader in("fuzz.sbck", bytes);
    (void)in.Describe();
    for (const std::string& name : in.FieldNames()) {
      Expect([&] { (void)in.GetString(name); });
      Expect([&] { (void)in.GetStrings(name); });
      Expect([&] { (void)in.GetInt(name); });
      Expect([&] { (void)in.GetInts(name); });
      Expect([&] { (void)in.GetU64s(name); });
      Expect([&] { (void)in.GetDouble(name); });
      Expect([&] { (void)in.GetDoubles(name); });
    }
  });
  // the readers behind `eval`, `render` and `--resume` take a path; in memory where there is a
  // tmpfs, since a write per execution to a disk shared with builds costs milliseconds
  static const std::string path = std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") +
                                  "/sb_fuzz_checkpoint_" + std::to_string(getpid()) + ".sbck";
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  static const sb::env::EnvSpec forward = sb::tasks::FindTask("walker-forward").spec({});
  static const sb::env::EnvSpec hurdle = sb::tasks::FindTask("walker-hurdle").spec({});
  static const std::vector<sb::env::EnvSpec> primitives = {
      forward, sb::tasks::FindTask("walker-jump").spec({})};
  Expect([&] { (void)sb::rl::Trainer::ReadCheckpointConfig(path); });
  Expect([&] { (void)sb::rl::Trainer::LoadPolicy(path, forward); });
  Expect([&] { (void)sb::hrl::HrlTrainer::ReadCheckpointConfig(path); });
  Expect([&] { (void)sb::hrl::LoadHrlModels(path, hurdle, primitives); });
  return 0;
}
