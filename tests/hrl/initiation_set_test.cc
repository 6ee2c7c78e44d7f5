#include "hrl/initiation_set.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "env/observation.h"
#include "rl/checkpoint.h"
#include "support/input_error.h"

namespace sb::hrl {
namespace {

env::EnvSpec TestSpec() {
  env::EnvSpec spec;
  spec.task = "walker-forward";
  spec.version = 3;
  env::ObsLayout().Add("joint", 4).Add("acc", 2).WriteTo(&spec);
  spec.act_dim = 2;
  return spec;
}

// An episode of `length` states whose entry (i, t) = t + i / 10.
Eigen::MatrixXd Episode(int obs_dim, int length) {
  Eigen::MatrixXd obs(obs_dim, length);
  for (int t = 0; t < length; ++t)
    for (int i = 0; i < obs_dim; ++i) obs(i, t) = t + i / 10.0;
  return obs;
}

InitiationSet SampleSet() {
  InitiationSet set = MakeInitiationSet(TestSpec(), 0.0, 0.2);
  CHECK(AddEpisode(Episode(6, 10), &set) == 2);  // rows 0, 1
  CHECK(AddEpisode(Episode(6, 7), &set) == 1);   // floor(1.4) = 1
  CHECK(AddEpisode(Episode(6, 4), &set) == 0);   // floor(0.8) = 0: kept, contributes nothing
  set.episodes_run = 5;
  return set;
}

std::string ErrorOf(const std::string& bytes) {
  return sb::testing::InputErrorOf([&] { ParseInitiationSet("f.sbis", bytes); });
}

// Rewrites the trailing CRC after an edit, so the structure checks behind it are reached.
std::string Reseal(std::string bytes) {
  bytes.resize(bytes.size() - 4);
  const uint32_t crc = rl::Crc32(bytes);
  bytes.append(reinterpret_cast<const char*>(&crc), 4);
  return bytes;
}

TEST_CASE("initiation set: AddEpisode keeps the leading portion of each episode") {
  const InitiationSet set = SampleSet();
  REQUIRE(set.num_states() == 3);
  CHECK(set.episode_rows == std::vector<int>{2, 1, 0});
  CHECK(set.states(0, 0) == 0.0f);
  CHECK(set.states(0, 1) == 1.0f);
  CHECK(set.states(0, 2) == 0.0f);  // first state of the second episode
  CHECK(set.states(5, 1) == doctest::Approx(1.5));

  InitiationSet middle = MakeInitiationSet(TestSpec(), 0.5, 1.0);
  CHECK(AddEpisode(Episode(6, 10), &middle) == 5);
  CHECK(middle.states(0, 0) == 5.0f);
  CHECK(middle.states(0, 4) == 9.0f);
}

TEST_CASE("initiation set: write/read round trip keeps every field and value") {
  const InitiationSet set = SampleSet();
  const auto path =
      (std::filesystem::temp_directory_path() / "sb_initiation_set_test.sbis").string();
  WriteInitiationSet(path, set);
  const InitiationSet back = ReadInitiationSet(path, TestSpec());
  std::filesystem::remove(path);
  CHECK(back.task == "walker-forward");
  CHECK(back.task_version == 3);
  REQUIRE(back.groups.size() == 2);
  CHECK(back.groups[0].name == "joint");
  CHECK(back.groups[1].name == "acc");
  CHECK(back.groups[1].start == 4);
  CHECK(back.groups[1].size == 2);
  CHECK(back.obs_dim == 6);
  CHECK(back.portion_start == 0.0);
  CHECK(back.portion_end == 0.2);
  CHECK(back.episodes_run == 5);
  CHECK(back.episode_rows == set.episode_rows);
  CHECK(back.states == set.states);
  CHECK(back.StatesAsDouble()(5, 1) == static_cast<double>(set.states(5, 1)));
}

TEST_CASE("initiation set: an empty set round-trips") {
  InitiationSet set = MakeInitiationSet(TestSpec(), 0.0, 1.0);
  set.episodes_run = 3;
  const InitiationSet back = ParseInitiationSet("mem", SerializeInitiationSet(set));
  CHECK(back.num_states() == 0);
  CHECK(back.obs_dim == 6);
  CHECK(back.episodes_run == 3);
}

TEST_CASE("initiation set: the layout is the documented one") {
  const std::string bytes = SerializeInitiationSet(SampleSet());
  CHECK(bytes.substr(0, 8) == std::string("SBINIT\r\n", 8));
  uint32_t version, name_len;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&name_len, bytes.data() + 12, 4);
  CHECK(version == kInitiationSetFormatVersion);
  CHECK(bytes.substr(16, name_len) == "walker-forward");
  // header: 8 + 4 + (4 + 14) + 4 + 4 + (4 + 5 + 4) + (4 + 3 + 4) + 4 + 16 + 4 + 4 + 3 * 4 + 8
  const size_t header = 8 + 4 + 18 + 4 + 4 + 13 + 11 + 4 + 16 + 4 + 4 + 12 + 8;
  CHECK(bytes.size() == header + 3 * 6 * sizeof(float) + 4);
  float first_row_last;
  std::memcpy(&first_row_last, bytes.data() + header + 5 * sizeof(float), 4);
  CHECK(first_row_last == doctest::Approx(0.5));
}

TEST_CASE("initiation set: damaged or foreign files are refused with the field named") {
  const std::string good = SerializeInitiationSet(SampleSet());
  CHECK(ErrorOf(good).empty());

  SUBCASE("too short") { CHECK(ErrorOf("SBIN").find("field 'magic'") != std::string::npos); }
  SUBCASE("wrong magic") {
    std::string bad = good;
    bad[2] = 'C';  // "SBCNIT": e.g. a checkpoint handed in by mistake
    CHECK(ErrorOf(bad).find("f.sbis: field 'magic': not an initiation-set file") !=
          std::string::npos);
  }
  SUBCASE("a checkpoint file") {
    rl::CheckpointWriter w;
    w.PutString("task", "walker-forward");
    CHECK(ErrorOf(w.Serialize()).find("field 'magic'") != std::string::npos);
  }
  SUBCASE("truncated") {
    const std::string msg = ErrorOf(good.substr(0, good.size() - 10));
    CHECK(msg.find("field 'checksum': file is truncated or corrupted") != std::string::npos);
  }
  SUBCASE("one flipped bit in the states") {
    std::string bad = good;
    bad[bad.size() - 9] ^= 0x10;
    CHECK(ErrorOf(bad).find("field 'checksum'") != std::string::npos);
  }
  SUBCASE("newer format version") {
    const std::string msg = ErrorOf(SerializeInitiationSet(SampleSet(), 2));
    CHECK(msg.find("field 'version': value '2'") != std::string::npos);
  }
  SUBCASE("structure: a state count that disagrees with the episodes, checksum resealed") {
    std::string bad = good;
    const size_t count_at = bad.size() - 4 - 3 * 6 * sizeof(float) - 8;
    const uint64_t four = 4;
    std::memcpy(bad.data() + count_at, &four, 8);
    CHECK(ErrorOf(Reseal(bad)).find("field 'count': value '4'") != std::string::npos);
  }
  SUBCASE("structure: missing states, checksum resealed") {
    std::string bad = good.substr(0, good.size() - 4 - sizeof(float));
    bad.append(4, '\0');
    CHECK(ErrorOf(Reseal(bad)).find("field 'states': file ends early") != std::string::npos);
  }
}

TEST_CASE("initiation set: a set for another task, version or layout is refused") {
  const InitiationSet set = SampleSet();
  const auto error_for = [&](const env::EnvSpec& spec) {
    return sb::testing::InputErrorOf([&] { CheckInitiationSetMatches("f.sbis", set, spec); });
  };
  CHECK(error_for(TestSpec()).empty());
  env::EnvSpec other = TestSpec();
  other.task = "walker-jump";
  CHECK(error_for(other) == "f.sbis: field 'task': value 'walker-forward': expected 'walker-jump'");
  env::EnvSpec newer = TestSpec();
  newer.version = 4;
  CHECK(error_for(newer).find("field 'task_version': value '3': expected '4'") !=
        std::string::npos);
  env::EnvSpec layout = TestSpec();
  env::ObsLayout().Add("joint", 4).Add("acc", 2).Add("curb", 2).WriteTo(&layout);
  CHECK(error_for(layout) ==
        "f.sbis: field 'groups': value 'joint:4,acc:2': expected 'joint:4,acc:2,curb:2'");
}

TEST_CASE("initiation set: group sizes that would overflow are refused (fuzz regression)") {
  const std::string path = std::string(SB_SOURCE_DIR) +
                           "/tests/fuzz/regressions/initiation_set_group_size_overflow.sbis";
  CHECK_THROWS_WITH_AS(ReadInitiationSet(path), doctest::Contains("field 'groups'"), InputError);
}

TEST_CASE("initiation set: a missing file names the path") {
  CHECK_THROWS_WITH_AS(ReadInitiationSet("/nonexistent/x.sbis"),
                       doctest::Contains("/nonexistent/x.sbis"), InputError);
}

}  // namespace
}  // namespace sb::hrl
