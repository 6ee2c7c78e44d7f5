// jaco-catch's observation-only catch (tasks/jaco_stateless_catch.h), the residual catch's base:
// a function of the observation alone that catches the reference's throws and the still throws
// of jaco-repetitive-catch.
#include <doctest/doctest.h>

#include <string>

#include "tasks/jaco_stateless_catch.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

// Episodes of seeds 1..episodes of jaco-catch with `settings` that the stateless catch ends in
// success, checking on every step that the action depends on the observation alone.
int StatelessCatches(const std::string& settings, int episodes, int* held_phase_steps) {
  auto env = MakeTask("jaco-catch", testing::Options(settings));
  const JacoKinematics kin(testing::Sim(*env).simulation().robot());
  const StatelessCatch catcher(kin), twin(kin);
  int caught = 0;
  for (int seed = 1; seed <= episodes; ++seed) {
    Eigen::VectorXd obs = env->Reset(seed);
    for (bool done = false; !done;) {
      StatelessCatch::Phase phase = StatelessCatch::kIntercept;
      const Eigen::VectorXd a = catcher.Act(obs, &phase);
      REQUIRE(a == twin.Act(obs));     // no state: a second instance acts the same
      REQUIRE(a == catcher.Act(obs));  // and the same instance again
      CHECK(a.cwiseAbs().maxCoeff() <= 1.0);
      *held_phase_steps += phase == StatelessCatch::kHold;
      const env::StepResult r = env->Step(a);
      done = r.terminated || r.truncated;
      caught += done && r.info.success;
      obs = r.obs;
    }
  }
  return caught;
}

TEST_CASE("stateless catch: a function of the observation that catches the reference's throws") {
  // measured: 0.93 of 1000 episodes (bc --demo stateless-catch --seed 500), 10 of seeds 1-10
  int held = 0;
  const int caught = StatelessCatches("", 10, &held);
  CHECK(caught >= 7);
  CHECK(held >= 50 * caught);  // a success holds the box for 50 steps
}

TEST_CASE("stateless catch: and jaco-repetitive-catch's still throws") {
  // measured: 300 of 300 (--set task.still_throw_prob=1 --seed 7); without the intercept
  // radius 0.74; 10 of seeds 1-10
  int held = 0;
  CHECK(StatelessCatches("still_throw_prob=1", 10, &held) >= 9);
}

}  // namespace
}  // namespace sb::tasks
