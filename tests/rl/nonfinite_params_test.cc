// Injected NaN parameters (issue 17): a trainer whose networks hold a NaN does not overwrite the
// last good checkpoint, and a checkpoint that holds one is refused on load, naming the field.
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <limits>

#include <doctest/doctest.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "point_mass_env.h"
#include "rl/checkpoint.h"
#include "rl/trainer.h"
#include "support/small_run.h"

namespace sb::rl {
namespace {

std::string ScratchDir() {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("sb_nonfinite_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

Trainer SmallTrainer() {
  TrainerConfig c = sb::testing::SmallRun<TrainerConfig>(
      {.seed = 3, .num_workers = 1, .steps_per_worker = 60, .max_iters = 10});
  c.algorithm = "trpo";
  return Trainer(c, [](int) { return std::make_unique<testing::PointMassEnv>(); });
}

// The file's bytes with element 0 of a float64 record set to NaN and the CRC-32 rewritten, so
// that only the value check can object (checkpoint.h's layout).
std::string PoisonFirstDouble(std::string bytes, const std::string& field) {
  const size_t at = bytes.find(field);
  REQUIRE(at != std::string::npos);
  const size_t payload = at + field.size() + 1 + 8;  // name, type byte, element count
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&bytes[payload], &nan, sizeof nan);
  const uint32_t crc = Crc32(std::string_view(bytes).substr(0, bytes.size() - 4));
  std::memcpy(&bytes[bytes.size() - 4], &crc, 4);
  return bytes;
}

TEST_CASE("a trainer with a NaN in its policy keeps the previous checkpoint") {
  const std::string dir = ScratchDir();
  const std::string path = dir + "/latest.sbck";
  Trainer trainer = SmallTrainer();
  trainer.RunIteration();
  trainer.SaveCheckpoint(path);
  const std::string good = ReadFile(path);

  ActorCritic poisoned = trainer.policy();
  poisoned.mutable_pi().mutable_params()[5] = std::numeric_limits<double>::quiet_NaN();
  Trainer fresh = SmallTrainer();  // SetInitialPolicy is for a trainer before its first iteration
  fresh.SetInitialPolicy(poisoned);
  CHECK_THROWS_WITH_AS(fresh.SaveCheckpoint(path),
                       doctest::Contains("field 'policy.pi.params' element 5 is nan"), InputError);
  CHECK(ReadFile(path) == good);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a checkpoint with a NaN parameter is refused on load, naming the field") {
  const std::string dir = ScratchDir();
  Trainer trainer = SmallTrainer();
  trainer.RunIteration();
  trainer.SaveCheckpoint(dir + "/good.sbck");
  for (const char* field : {"policy.pi.params", "policy.logstd", "policy.vf.params"}) {
    CAPTURE(field);
    const std::string path = dir + "/poisoned.sbck";
    WriteFileAtomic(path, PoisonFirstDouble(ReadFile(dir + "/good.sbck"), field));
    Trainer resumed = SmallTrainer();
    const std::string expected = path + ": field '" + field + "': element 0 is nan";
    CHECK_THROWS_WITH_AS(resumed.LoadCheckpoint(path), doctest::Contains(expected.c_str()),
                         InputError);
    CHECK(resumed.iteration() == 0);  // nothing taken from it
    const std::string named = std::string("field '") + field + "'";
    CHECK_THROWS_WITH_AS(Trainer::LoadPolicy(path, resumed.spec()),
                         doctest::Contains(named.c_str()), InputError);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sb::rl
