// jaco-catch's scripted catch (tasks/jaco_scripted_catch.h) and the curriculum it drives
// (demo_start_*): starts part-way along a scripted catch, drawn after the reference's reset.
#include <doctest/doctest.h>

#include <cmath>

#include "tasks/jaco_catch.h"
#include "tasks/jaco_scripted_catch.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;

TEST_CASE("scripted catch: catches and holds the thrown box out of the reset distribution") {
  // 78 of 100 with the training's randomisation (bc --demo scripted-catch); the reference's
  // success is 50 held steps, in the hand (< 0.06 m) and off the ground
  testing::ScriptedEpisodes<ScriptedCatch> scripted("jaco-catch");
  int caught = 0;
  const int episodes = 20;
  for (int seed = 1; seed <= episodes; ++seed) {
    int steps = 0;
    const env::StepResult last = scripted.Run(
        seed,
        [](const ScriptedCatch& catcher, const Eigen::VectorXd&) {
          // the plan meets the box where it falls through 0.35 m, about 44 env steps after the
          // throw
          CHECK(catcher.intercept_step() == doctest::Approx(44).epsilon(0.1));
        },
        [&](const env::StepResult&) { ++steps; });
    caught += last.info.success;
    if (last.info.success) CHECK(steps >= 50);  // success needs 50 held steps
  }
  CHECK(caught >= episodes / 2);
}

TEST_CASE("jaco-catch demo starts: late starts begin with the box in the hand, the count afresh") {
  auto demo = kJacoCatchTask.make(
      Options("demo_start_prob=1,demo_start_min_steps=60,demo_start_max_steps=60"));
  auto reference = kJacoCatchTask.make(Options());
  int in_hand = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    const Eigen::VectorXd start = demo->Reset(seed);
    // the reference's start has the box 2 m away, just thrown
    CHECK(testing::HandObjectDistance(reference->Reset(seed)) > 1.0);
    if (!(testing::HandObjectDistance(start) < 0.06 && start[11] > 0.05)) continue;
    ++in_hand;
    // held from the first step on, success comes only at the 50th held step of this episode
    int steps = 0;
    bool success = false, ended = false;
    while (!ended && steps < 200) {
      const env::StepResult r = demo->Step(Eigen::VectorXd::Zero(9));
      ++steps;
      success = r.info.success;
      ended = r.terminated || r.truncated;
    }
    if (success) CHECK(steps >= 50);
  }
  CHECK(in_hand >= 5);
}

}  // namespace
}  // namespace sb::tasks
