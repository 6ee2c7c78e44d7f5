#include "hrl/skill_library.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "rl/trainer.h"
#include "support/input_error.h"
#include "tests/rl/point_mass_env.h"

namespace sb::hrl {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system temp dir, removed at scope exit.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("sb_skill_library_test_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string str() const { return path.string(); }
};

rl::TrainerConfig SmallConfig() {
  rl::TrainerConfig c;
  c.num_workers = 1;
  c.steps_per_worker = 64;
  c.max_iters = 1;
  c.seed = 7;
  return c;
}

RunConfig SampleRunConfig() {
  RunConfig rc;
  rc.task = "point-mass-reach";
  rc.reward = "dense";
  rc.task_overrides = {{"goal_radius", "0.25", "x", 0}, {"x_vel_limit", "3", "x", 0}};
  rc.trainer = SmallConfig();
  rc.trainer.algorithm = "ppo";
  rc.trainer.input_groups = "joint,goal";
  rc.trainer.trpo.max_kl = 0.02;
  return rc;
}

// Trains one tiny iteration and stores it as a skill directory (config.toml + latest.sbck).
void WriteSkill(const std::string& dir, const RunConfig& rc) {
  fs::create_directories(dir);
  WriteFileAtomic(dir + "/" + kRunConfigFile, FormatRunConfig(rc));
  rl::Trainer trainer(rc.trainer,
                      [](int) { return std::make_unique<rl::testing::PointMassEnv>(); });
  rl::Trainer::RunOptions options;
  options.out_dir = dir;
  trainer.Run(options);
}

using sb::testing::InputErrorOf;

TEST_CASE("skill library: config.toml round-trips every field") {
  const RunConfig rc = SampleRunConfig();
  const std::string text = FormatRunConfig(rc);
  CHECK(text.find("kind = \"skill\"\n") != std::string::npos);
  CHECK(text.find("task.goal_radius = \"0.25\"\n") != std::string::npos);
  CHECK(text.find("trpo.max_kl = 0.02") != std::string::npos);
  const RunConfig back = ParseRunConfig("config.toml", text);
  CHECK(back.kind == "skill");
  CHECK(back.task == rc.task);
  CHECK(back.reward == "dense");
  REQUIRE(back.task_overrides.size() == 2);
  CHECK(back.task_overrides[0].key == "goal_radius");
  CHECK(back.task_overrides[0].value == "0.25");
  CHECK(back.trainer.input_groups == "joint,goal");
  CHECK(RunConfigDifferences(rc, back).empty());
  CHECK(rl::ConfigToStrings(back.trainer) == rl::ConfigToStrings(rc.trainer));
  CHECK(back.init_from.empty());
  CHECK(text.find("init_from") == std::string::npos);  // written only for a warm start
  // a warm start's source is recorded and read back, and not a difference on resume
  RunConfig warm = rc;
  warm.init_from = "robots/walker2d/skills/walker-forward/latest.sbck";
  const RunConfig warm_back = ParseRunConfig("config.toml", FormatRunConfig(warm));
  CHECK(warm_back.init_from == warm.init_from);
  CHECK(!warm_back.init_logstd);
  CHECK(RunConfigDifferences(rc, warm_back).empty());
  // and so is its log sigma (train-skill --init-logstd), exactly
  warm.init_logstd = -4.5 + 1e-13;
  const std::string warm_text = FormatRunConfig(warm);
  CHECK(warm_text.find("init_logstd = ") != std::string::npos);
  const RunConfig narrow_back = ParseRunConfig("config.toml", warm_text);
  REQUIRE(narrow_back.init_logstd);
  CHECK(*narrow_back.init_logstd == *warm.init_logstd);
  CHECK(RunConfigDifferences(warm_back, narrow_back).empty());
}

TEST_CASE("skill library: a bad init_logstd names the file, line and value") {
  const std::string head = "kind = \"skill\"\ntask = \"jaco-toss\"\n";
  CHECK_THROWS_WITH_AS(
      ParseRunConfig("c.toml", head + "init_from = \"a.sbck\"\ninit_logstd = \"x\"\n"),
      doctest::Contains("c.toml:4: key 'init_logstd': value 'x'"), InputError);
  CHECK_THROWS_WITH_AS(
      ParseRunConfig("c.toml", head + "init_from = \"a.sbck\"\ninit_logstd = nan\n"),
      doctest::Contains("expected a finite number"), InputError);
  CHECK_THROWS_WITH_AS(ParseRunConfig("c.toml", head + "init_logstd = -4\n"),
                       doctest::Contains("c.toml: key 'init_logstd': set, but no init_from"),
                       InputError);
}

TEST_CASE("skill library: differences name each differing key with both values") {
  const RunConfig a = SampleRunConfig();
  RunConfig b = a;
  b.trainer.trpo.max_kl = 0.01;
  b.trainer.seed = 8;
  b.reward = "sparse";
  const auto diffs = RunConfigDifferences(a, b);
  REQUIRE(diffs.size() == 3);
  CHECK(diffs[0] == "reward: 'dense' vs 'sparse'");
  CHECK(diffs[1] == "seed: '7' vs '8'");
  CHECK(diffs[2].rfind("trpo.max_kl: '0.02", 0) == 0);
  RunConfig c = a;
  c.task_overrides.pop_back();
  CHECK(RunConfigDifferences(a, c) ==
        std::vector<std::string>{"task.*: 'goal_radius=0.25,x_vel_limit=3' vs 'goal_radius=0.25'"});
  RunConfig d = a;  // the update's thread count changes the speed only: a resume may change it
  d.trainer.update_threads = 1;
  CHECK(RunConfigDifferences(a, d).empty());
}

TEST_CASE("skill library: bad config files are InputErrors naming line and key") {
  CHECK(InputErrorOf([] {
          ParseRunConfig("c.toml", "kind = \"skill\"\ntask = \"a\"\nbogus = 1\n");
        }).find("c.toml:3: field 'bogus': unknown setting") != std::string::npos);
  CHECK(InputErrorOf([] { ParseRunConfig("c.toml", "task = \"a\"\n"); }) ==
        "c.toml: key 'kind': missing");
  CHECK(InputErrorOf([] {
          ParseRunConfig("c.toml", "kind = \"hrl\"\ntask = \"a\"\n");
        }).find("key 'kind': value 'hrl': expected 'skill'") != std::string::npos);
  CHECK(InputErrorOf([] { ParseRunConfig("c.toml", "kind = \"skill\"\n"); }) ==
        "c.toml: key 'task': missing");
  CHECK(InputErrorOf([] {
          ParseRunConfig("c.toml", "kind = \"skill\"\ntask = \"a\"\nreward = x\n");
        }).find("c.toml:3: key 'reward': value 'x'") != std::string::npos);
}

TEST_CASE("skill library: ReadRunKind reads only the kind, of any trainer") {
  TempDir dir("kind");
  WriteFileAtomic(dir.str() + "/config.toml",
                  "kind = \"hrl\"\ntask = \"walker-hurdle\"\nfoo = 1\n");
  CHECK(ReadRunKind(dir.str()) == "hrl");
  CHECK(InputErrorOf([&] { ReadRunKind(dir.str() + "/nope"); }).find("config.toml: missing") !=
        std::string::npos);
}

TEST_CASE("skill library: a trained skill loads by task name with its normaliser") {
  TempDir lib("load");
  const std::string dir = SkillDir(lib.str(), "point-mass-reach");
  RunConfig rc;
  rc.task = "point-mass-reach";
  rc.trainer = SmallConfig();
  WriteSkill(dir, rc);
  CHECK(ListSkills(lib.str()) == std::vector<std::string>{"point-mass-reach"});

  rl::testing::PointMassEnv env;
  const Skill skill = LoadSkill(lib.str(), env.spec());
  CHECK(skill.dir == dir);
  CHECK(skill.config.task == rc.task);
  const rl::ActorCritic direct = rl::Trainer::LoadPolicy(dir + "/latest.sbck", env.spec());
  CHECK(skill.policy.GetParams() == direct.GetParams());
  // the normaliser has seen one iteration's observations, not its initial state
  CHECK(skill.policy.normalizer().stats()[0].count() > 1.0);
  // the loaded policy acts exactly as the checkpoint's
  rl::ActorCritic::ActWorkspace ws1, ws2;
  Eigen::VectorXd a1(env.spec().act_dim), a2(env.spec().act_dim);
  const Eigen::VectorXd obs = env.Reset(3);
  CHECK(skill.policy.Act(obs, true, nullptr, &ws1, a1) == direct.Act(obs, true, nullptr, &ws2, a2));
  CHECK(a1 == a2);
}

TEST_CASE("skill library: missing or mismatched skills are clear errors") {
  TempDir lib("errors");
  rl::testing::PointMassEnv env;
  const auto load_error = [&](const env::EnvSpec& spec) {
    return InputErrorOf([&] { LoadSkill(lib.str(), spec); });
  };
  // point-mass-reach's skill directory with only a config.toml, of a run on `task`
  const auto write_config_only = [&](const std::string& task) {
    const std::string dir = SkillDir(lib.str(), "point-mass-reach");
    fs::create_directories(dir);
    RunConfig rc;
    rc.task = task;
    WriteFileAtomic(dir + "/config.toml", FormatRunConfig(rc));
  };
  SUBCASE("no skill: the message lists what the library holds") {
    CHECK(load_error(env.spec())
              .find("no skill for task '" + std::string("point-mass-reach") + "' in '" + lib.str() +
                    "' (it holds: none)") != std::string::npos);
  }
  SUBCASE("config without a checkpoint") {
    write_config_only("point-mass-reach");
    CHECK(load_error(env.spec()).find("latest.sbck: missing") != std::string::npos);
  }
  SUBCASE("a directory whose config is for another task") {
    write_config_only("walker-jump");
    CHECK(load_error(env.spec()).find("key 'task': value 'walker-jump': expected") !=
          std::string::npos);
  }
  SUBCASE("a checkpoint for another observation layout") {
    RunConfig rc;
    rc.task = "point-mass-reach";
    rc.trainer = SmallConfig();
    WriteSkill(SkillDir(lib.str(), rc.task), rc);
    env::EnvSpec other = env.spec();
    other.version += 1;
    CHECK(load_error(other).find("field 'task_version'") != std::string::npos);
  }
  SUBCASE("no directory at all") {
    CHECK(InputErrorOf([&] {
            LoadSkillFromDir(lib.str() + "/x", env.spec());
          }).find("skill directory does not exist") != std::string::npos);
  }
}

TEST_CASE("skill library: the default library is robots/<robot>/skills in the repo") {
  const std::string d = DefaultSkillsDir("walker2d");
  const std::string tail = "/robots/walker2d/skills";
  REQUIRE(d.size() > tail.size());
  CHECK(d.substr(d.size() - tail.size()) == tail);
}

}  // namespace
}  // namespace sb::hrl
