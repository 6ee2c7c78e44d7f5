// jaco-catch's still_throw_prob (not the reference's; docs/tasks_jaco.md): a throw from rest,
// without the random pre-steps, as jaco-repetitive-catch throws every box (tasks.md 7.6).
#include <set>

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

// The env step (1-based) on which the box starts to fly, within `limit` steps of zero action; 0
// if it never does. A hanging box falls for one step before each restore (vz about -0.08 m/s).
int ThrowStep(env::Env& env, uint64_t seed, int limit) {
  env.Reset(seed);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(env.spec().act_dim);
  for (int t = 1; t <= limit; ++t)
    if (env.Step(zero).obs[16 + 9 + 2] < -0.3) return t;  // qvel's box vz
  return 0;
}

TEST_CASE("jaco-catch still_wait_max: the box hangs U{0..N} steps, then flies as a still throw") {
  auto still = kJacoCatchTask.make(Options("still_throw_prob=1"));
  auto waiting = kJacoCatchTask.make(Options("still_throw_prob=1,still_wait_max=49"));
  std::set<int> hang_lengths;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    // a still throw flies from its first step; the keep-catch box is thrown on step h + 1
    CHECK(ThrowStep(*still, seed, 5) == 1);
    const int throw_step = ThrowStep(*waiting, seed, 80);
    REQUIRE(throw_step >= 1);
    CHECK(throw_step <= 50);
    hang_lengths.insert(throw_step - 1);
    // while it hangs the box stays at (0, 2, 1.5)
    Eigen::VectorXd obs = waiting->Reset(seed);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(waiting->spec().act_dim);
    for (int t = 1; t < throw_step; ++t) obs = waiting->Step(zero).obs;
    CHECK(std::abs(obs[11] - 1.5) < 0.005);
    // and then flies as a still throw does (the throw's draws differ: a few cm)
    for (int t = 0; t < 30; ++t) obs = waiting->Step(zero).obs;
    CHECK(std::abs(obs[11] - BoxHeightAfter(*still, seed, 30)) < 0.05);
  }
  CHECK(hang_lengths.size() >= 6);  // the length is drawn, not fixed
}

TEST_CASE("jaco-catch still_wait_max: 0 is the still throw bit for bit; bad values refused") {
  auto still = kJacoCatchTask.make(Options("still_throw_prob=1"));
  auto zero_wait = kJacoCatchTask.make(Options("still_throw_prob=1,still_wait_max=0"));
  for (uint64_t seed : {6u, 7u})
    CHECK(BoxHeightAfter(*still, seed, 40) == BoxHeightAfter(*zero_wait, seed, 40));
  // the reference's throws never hang
  auto reference = kJacoCatchTask.make(Options());
  auto reference_wait = kJacoCatchTask.make(Options("still_wait_max=49"));
  for (uint64_t seed : {8u, 9u})
    CHECK(BoxHeightAfter(*reference, seed, 40) == BoxHeightAfter(*reference_wait, seed, 40));
  CHECK_THROWS_AS(kJacoCatchTask.make(Options("still_wait_max=-1")), InputError);
  CHECK_THROWS_WITH_AS(kJacoCatchTask.make(Options("still_wait_max=10,demo_start_prob=0.5")),
                       doctest::Contains("use one of them"), InputError);
}

}  // namespace
}  // namespace sb::tasks
