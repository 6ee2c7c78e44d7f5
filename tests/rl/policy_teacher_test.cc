// `bc --demo policy` (cli/policy_teacher.h): the teacher acts with its checkpoint's mean on
// any primitive, whatever network the student will have; a wrong count of checkpoints, or a
// checkpoint of another task, is refused.
#include <unistd.h>

#include <filesystem>

#include <doctest/doctest.h>

#include "cli/demo_controllers.h"
#include "common/error.h"
#include "rl/trainer.h"
#include "tasks/registry.h"

namespace sb::cli {
namespace {

struct TempDir {
  TempDir()
      : path(std::filesystem::temp_directory_path() /
             ("sb_policy_teacher_test_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::filesystem::path path;
};

std::string SavePolicy(const std::string& task, int hidden_size, const TempDir& dir) {
  rl::TrainerConfig c;
  c.seed = 3;
  c.num_workers = 1;
  c.network.hidden_size = hidden_size;
  rl::Trainer trainer(c, [&](int) { return tasks::MakeTask(task, {}); });
  const std::string path = (dir.path / (task + ".sbck")).string();
  trainer.SaveCheckpoint(path);
  return path;
}

TEST_CASE("policy teacher: acts with the checkpoint's mean, on any primitive") {
  const TempDir dir;
  const std::string path = SavePolicy("walker-jump", 16, dir);
  auto env = tasks::MakeTask("walker-jump", {});
  const rl::DemoController teacher = MakeDemoController("policy", "walker-jump", *env, {path});
  const rl::ActorCritic policy = rl::Trainer::LoadPolicy(path, env->spec(), false);
  rl::ActorCritic::ActWorkspace ws;
  Eigen::VectorXd mean(policy.act_dim());
  Eigen::VectorXd obs = env->Reset(5);
  teacher.reset(obs);
  for (int t = 0; t < 20; ++t) {
    policy.Act(obs, /*deterministic=*/true, nullptr, &ws, mean);
    const Eigen::VectorXd a = teacher.act(obs);
    CHECK(a == mean);
    CHECK(teacher.act(obs) == a);  // no hidden state
    obs = env->Step(a).obs;
  }
}

TEST_CASE("policy teacher: refused without exactly one checkpoint, or for another task") {
  const TempDir dir;
  const std::string path = SavePolicy("walker-forward", 8, dir);
  auto env = tasks::MakeTask("walker-jump", {});
  CHECK_THROWS_WITH_AS(MakeDemoController("policy", "walker-jump", *env, {}),
                       doctest::Contains("--demo policy needs one checkpoint, got 0"), InputError);
  CHECK_THROWS_WITH_AS(MakeDemoController("policy", "walker-jump", *env, {path, path}),
                       doctest::Contains("--demo policy needs one checkpoint, got 2"), InputError);
  CHECK_THROWS_AS(MakeDemoController("policy", "walker-jump", *env, {path}), InputError);
}

}  // namespace
}  // namespace sb::cli
