// Skill starts (hrl/skill_starts.h): the start.* keys in config.toml, and the env whose resets
// let other skills act first, on walker-balance with untrained walker policies.
#include "hrl/skill_starts.h"

#include <memory>
#include <string>

#include <doctest/doctest.h>

#include "common/error.h"
#include "common/rng.h"
#include "hrl/skill_library.h"
#include "rl/normalizer.h"
#include "support/input_error.h"
#include "tasks/registry.h"

namespace sb::hrl {
namespace {

std::shared_ptr<const rl::ActorCritic> UntrainedPolicy(const env::EnvSpec& spec, uint64_t seed) {
  Rng rng(seed);
  return std::make_shared<const rl::ActorCritic>(spec, rl::DefaultInputGroups(spec),
                                                 rl::NetworkConfig{}, &rng);
}

const std::string kHead = "kind = \"skill\"\ntask = \"walker-balance\"\n";

TEST_CASE("skill starts: the start keys round-trip through config.toml, absent when unset") {
  RunConfig config;
  config.task = "walker-balance";
  CHECK(FormatRunConfig(config).find("start.") == std::string::npos);
  config.start.skills = {"walker-forward", "walker-backward"};
  config.start.prob = 0.5;
  config.start.min_steps = 20;
  config.start.max_steps = 150;
  const std::string text = FormatRunConfig(config);
  CHECK(text.find("start.skills = \"walker-forward+walker-backward\"\n") != std::string::npos);
  const RunConfig back = ParseRunConfig("config.toml", text);
  CHECK(back.start.skills == config.start.skills);
  CHECK(back.start.prob == 0.5);
  CHECK(back.start.min_steps == 20);
  CHECK(back.start.max_steps == 150);
  CHECK(FormatRunConfig(back) == text);
  // they change the training: a resume with other starts is refused
  RunConfig other = back;
  other.start.prob = 0.25;
  CHECK(RunConfigDifferences(back, other).size() == 1);
}

TEST_CASE("skill starts: bad keys and values name the file, line and key") {
  CHECK(testing::InputErrorOf([] { ParseRunConfig("c.toml", kHead + "start.prob = 2\n"); }) ==
        "c.toml: key 'start.prob': value 2: must be in [0, 1]");
  CHECK(testing::InputErrorOf([] { ParseRunConfig("c.toml", kHead + "start.prob = 0.5\n"); }) ==
        "c.toml: key 'start.skills': missing, but start.prob is set");
  CHECK(testing::InputErrorOf([] {
          ParseRunConfig("c.toml", kHead + "start.skills = \"a+a\"\nstart.prob = 1\n");
        }) == "c.toml: key 'start.skills': 'a' listed twice");
  CHECK(testing::InputErrorOf([] {
          ParseRunConfig("c.toml", kHead +
                                       "start.skills = \"a\"\nstart.min_steps = 9\n"
                                       "start.max_steps = 3\n");
        }) == "c.toml: key 'start.max_steps': value 3: below start.min_steps 9");
  CHECK(testing::InputErrorOf([] {
          ParseRunConfig("c.toml", kHead + "start.skils = \"a\"\n");
        }).find("c.toml:3: key 'start.skils': unknown") == 0);
  CHECK(testing::InputErrorOf([] {
          ParseRunConfig("c.toml", kHead + "start.skills = \"a+\"\n");
        }).find("c.toml:3: key 'start.skills': value 'a+': an empty skill name") == 0);
  CHECK(testing::InputErrorOf([] {
          ParseRunConfig("c.toml", kHead + "start.min_steps = x\n");
        }).find("c.toml:3: key 'start.min_steps': value 'x': expected an integer") == 0);
}

TEST_CASE("skill starts: prob 0 is the task's own reset; prob 1 runs a skill first, by the seed") {
  const auto make = [] { return tasks::MakeTask("walker-balance"); };
  const env::EnvSpec spec = make()->spec();
  const std::vector<std::shared_ptr<const rl::ActorCritic>> starters = {UntrainedPolicy(spec, 1),
                                                                        UntrainedPolicy(spec, 2)};
  SkillStarts starts;
  starts.skills = {"a", "b"};
  starts.min_steps = 3;
  starts.max_steps = 12;
  starts.prob = 0.0;
  auto plain = make();
  SkillStartEnv off(make(), starters, starts);
  starts.prob = 1.0;
  SkillStartEnv on(make(), starters, starts), again(make(), starters, starts);
  int moved = 0;
  bool both_skills[2] = {false, false};
  for (uint64_t seed = 0; seed < 12; ++seed) {
    const Eigen::VectorXd reference = plain->Reset(seed);
    CHECK((off.Reset(seed).array() == reference.array()).all());
    CHECK(off.last_skill() == -1);
    const Eigen::VectorXd started = on.Reset(seed);
    CHECK((again.Reset(seed).array() == started.array()).all());  // a function of the seed
    if (on.last_skill() < 0) continue;  // every attempt fell: the plain reset
    both_skills[on.last_skill()] = true;
    CHECK(on.last_start_steps() >= 3);
    CHECK(on.last_start_steps() <= 12);
    CHECK(on.elapsed_steps() == on.last_start_steps());  // the clock counts the start
    moved += (started.array() != reference.array()).any();
  }
  CHECK(moved >= 8);
  CHECK(both_skills[0]);
  CHECK(both_skills[1]);
  // a skill may read the head of the observation: walker-forward's policy starts walker-jump,
  // whose observation adds the curb group after forward's
  const auto make_jump = [] { return tasks::MakeTask("walker-jump"); };
  const env::EnvSpec forward = tasks::MakeTask("walker-forward")->spec();
  REQUIRE(forward.obs_dim < make_jump()->spec().obs_dim);
  SkillStartEnv jump(make_jump(), {UntrainedPolicy(forward, 4)}, SkillStarts{{"f"}, 1.0, 5, 9});
  SkillStartEnv jump_again(make_jump(), {UntrainedPolicy(forward, 4)},
                           SkillStarts{{"f"}, 1.0, 5, 9});
  int jump_started = 0;
  for (uint64_t seed = 0; seed < 4; ++seed) {
    const Eigen::VectorXd a = jump.Reset(seed);
    CHECK((jump_again.Reset(seed).array() == a.array()).all());
    if (jump.last_skill() < 0) continue;
    ++jump_started;
    CHECK(jump.elapsed_steps() == jump.last_start_steps());
  }
  CHECK(jump_started >= 1);
  // a policy of another size is refused by name
  const env::EnvSpec jaco = tasks::MakeTask("jaco-pick")->spec();
  CHECK_THROWS_WITH_AS(
      SkillStartEnv(make(), {UntrainedPolicy(jaco, 3)}, SkillStarts{{"jaco-pick"}, 1.0, 1, 2}),
      doctest::Contains("start.skills: 'jaco-pick' reads 49 observations"), InputError);
}

}  // namespace
}  // namespace sb::hrl
