// `bc --demo catch-experts` (cli/catch_teachers.h): the throw's kind read from the first
// observation agrees with the kind jaco-catch drew, on the training's randomised resets; each
// episode's actions are the chosen checkpoint's means; a wrong count of checkpoints, or
// checkpoints given to a scripted controller, is refused.
#include <unistd.h>

#include <filesystem>

#include <doctest/doctest.h>

#include "cli/demo_controllers.h"
#include "common/error.h"
#include "rl/trainer.h"
#include "tasks/registry.h"

namespace sb::cli {
namespace {

std::unique_ptr<env::Env> Catch(double still_throw_prob) {
  tasks::TaskOptions options;
  options.overrides = {{"still_throw_prob", std::to_string(still_throw_prob), "test", 0}};
  return tasks::MakeTask("jaco-catch", options);
}

TEST_CASE("catch-experts: the first observation tells the two kinds of throw apart") {
  for (const double still : {0.0, 1.0}) {
    auto env = Catch(still);
    for (uint64_t seed = 0; seed < 12; ++seed) {
      CAPTURE(still);
      CAPTURE(seed);
      const Eigen::VectorXd obs = env->Reset(seed);
      CHECK(CatchTeacherIndex(obs) == static_cast<int>(still));
    }
  }
}

TEST_CASE("catch-experts: each episode acts with its throw's checkpoint, by the mean") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("sb_catch_teachers_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto env = Catch(0.5);
  std::vector<std::string> paths;
  for (const uint64_t seed : {1, 2}) {  // two differently initialised policies
    rl::TrainerConfig c;
    c.seed = seed;
    c.num_workers = 1;
    rl::Trainer trainer(c, [](int) { return Catch(0.5); });
    paths.push_back((dir / ("p" + std::to_string(seed) + ".sbck")).string());
    trainer.SaveCheckpoint(paths.back());
  }
  const rl::DemoController teacher = MakeDemoController("catch-experts", "jaco-catch", *env, paths);
  rl::ActorCritic::ActWorkspace ws;
  Eigen::VectorXd mean(9);
  bool saw[2] = {false, false};
  for (uint64_t seed = 0; seed < 8; ++seed) {
    const Eigen::VectorXd first = env->Reset(seed);
    const int kind = CatchTeacherIndex(first);
    saw[kind] = true;
    const rl::ActorCritic expert = rl::Trainer::LoadPolicy(paths[kind], env->spec(), false);
    teacher.reset(first);
    Eigen::VectorXd obs = first;
    for (int t = 0; t < 5; ++t) {
      expert.Act(obs, /*deterministic=*/true, nullptr, &ws, mean);
      const Eigen::VectorXd a = teacher.act(obs);
      CHECK(a == mean);
      obs = env->Step(a).obs;
    }
  }
  CHECK(saw[0]);
  CHECK(saw[1]);
  std::filesystem::remove_all(dir);
}

TEST_CASE("catch-experts: refused without two checkpoints; scripted controllers take none") {
  auto env = Catch(0.0);
  CHECK_THROWS_WITH_AS(MakeDemoController("catch-experts", "jaco-catch", *env, {"a.sbck"}),
                       doctest::Contains("catch-experts needs two checkpoints"), InputError);
  CHECK_THROWS_WITH_AS(MakeDemoController("scripted-catch", "jaco-catch", *env, {"a.sbck"}),
                       doctest::Contains("is scripted and takes no checkpoints"), InputError);
  CHECK_THROWS_WITH_AS(MakeDemoController("catch-experts", "jaco-pick", *env, {"a", "b"}),
                       doctest::Contains("no demonstration controller for task 'jaco-pick'"),
                       InputError);
}

}  // namespace
}  // namespace sb::cli
