// libFuzzer harness: the checkpoint reader and what reads skill (rl-trainer) and HRL checkpoints.
// The harness rewrites the trailing CRC-32 of each input, or nearly every mutation would stop at
// the checksum and the record parser behind it would go unexplored. Any input must be read or
// throw InputError; anything else is a bug.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "fuzz/fuzz_harness.h"
#include "hrl/hrl_trainer.h"
#include "rl/checkpoint.h"
#include "rl/trainer.h"
#include "tasks/registry.h"

using sb::fuzz::ReadOrRefuse;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes = sb::fuzz::WithValidCrc(data, size);
  ReadOrRefuse([&] {
    const sb::rl::CheckpointReader in("fuzz.sbck", bytes);
    (void)in.Describe();
    for (const std::string& name : in.FieldNames()) {
      ReadOrRefuse([&] { (void)in.GetString(name); });
      ReadOrRefuse([&] { (void)in.GetStrings(name); });
      ReadOrRefuse([&] { (void)in.GetInt(name); });
      ReadOrRefuse([&] { (void)in.GetInts(name); });
      ReadOrRefuse([&] { (void)in.GetU64s(name); });
      ReadOrRefuse([&] { (void)in.GetDouble(name); });
      ReadOrRefuse([&] { (void)in.GetDoubles(name); });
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
  ReadOrRefuse([&] { (void)sb::rl::Trainer::ReadCheckpointConfig(path); });
  ReadOrRefuse([&] { (void)sb::rl::Trainer::LoadPolicy(path, forward); });
  ReadOrRefuse([&] { (void)sb::hrl::HrlTrainer::ReadCheckpointConfig(path); });
  ReadOrRefuse([&] { (void)sb::hrl::LoadHrlModels(path, hurdle, primitives); });
  return 0;
}
