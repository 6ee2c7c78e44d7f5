// jaco-catch's still_throw_prob (not the reference's; docs/tasks_jaco.md): a throw from rest,
// without the random pre-steps, as jaco-repetitive-catch throws every box (tasks.md 7.6).
#include <doctest/doctest.h>

#include "common/error.h"
#include "tasks/jaco_catch.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;

// The box's height after `steps` env steps of zero action from a reset with this seed.
double BoxHeightAfter(env::Env& env, uint64_t seed, int steps) {
  Eigen::VectorXd obs = env.Reset(seed);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(env.spec().act_dim);
  for (int t = 0; t < steps; ++t) obs = env.Step(zero).obs;
  return obs[11];  // qpos[11]: the box's z
}

TEST_CASE(
    "jaco-catch still throws fly as jaco-repetitive-catch's first throw, above the reference's") {
  auto reference = kJacoCatchTask.make(Options());
  auto still = kJacoCatchTask.make(Options("still_throw_prob=1"));
  auto keep_catch = kJacoKeepCatchTask.make(Options());
  for (uint64_t seed : {1u, 2u, 3u}) {
    const double z_reference = BoxHeightAfter(*reference, seed, 30);
    const double z_still = BoxHeightAfter(*still, seed, 30);
    // the complex task throws at its first step, so 31 of its steps are the still throw's 30
    const double z_keep = BoxHeightAfter(*keep_catch, seed, 31);
    // the throw's direction and force are drawn alike (dx, dy in U(0, 0.1)): a few cm apart
    CHECK(std::abs(z_still - z_keep) < 0.05);
    // the reference's box has fallen 0.08 s before the throw (0.78 m/s down): ~0.2 m lower
    CHECK(z_still - z_reference > 0.15);
  }
}

TEST_CASE("jaco-catch still_throw_prob: off by default, refused outside [0, 1]") {
  auto reference = kJacoCatchTask.make(Options());
  auto off = kJacoCatchTask.make(Options("still_throw_prob=0"));
  for (uint64_t seed : {4u, 5u})
    CHECK((reference->Reset(seed).array() == off->Reset(seed).array()).all());
  CHECK_THROWS_AS(kJacoCatchTask.make(Options("still_throw_prob=1.5")), InputError);
  CHECK_THROWS_AS(kJacoCatchTask.make(Options("still_throw_prob=-0.1")), InputError);
}

}  // namespace
}  // namespace sb::tasks
