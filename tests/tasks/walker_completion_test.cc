// Completion tests on constructed observation sequences (tasks.md 4.1-4.5, algorithms.md 0.5).
#include "tasks/walker_completion.h"

#include <doctest/doctest.h>

namespace sb::tasks {
namespace {

Eigen::VectorXd Ob(int size, double ob26, double height = 1.2) {
  Eigen::VectorXd ob = Eigen::VectorXd::Zero(size);
  ob[0] = height;
  if (size > 26) ob[26] = ob26;
  return ob;
}

TEST_CASE("ForwardDone: 28-d obstacle detected, 27-d past the target, 26-d never") {
  CHECK_FALSE(ForwardDone(Ob(28, 5.1)));
  CHECK(ForwardDone(Ob(28, 5.0999)));
  CHECK(ForwardDone(Ob(28, 3.9)));
  CHECK_FALSE(ForwardDone(Ob(27, 0.0)));
  CHECK(ForwardDone(Ob(27, -1e-9)));
  CHECK_FALSE(ForwardDone(Ob(26, -5.0)));
}

TEST_CASE("BackwardDone: ob[26] > 0") {
  CHECK(BackwardDone(Ob(27, 0.01)));
  CHECK_FALSE(BackwardDone(Ob(27, 0.0)));
  CHECK_FALSE(BackwardDone(Ob(27, -3.0)));
  CHECK_FALSE(BackwardDone(Ob(26, 0.0)));
}

TEST_CASE("BalanceCompletion: 100 consecutive calls above 0.8 m; a dip breaks it for good") {
  BalanceCompletion done;
  CHECK_FALSE(done.Update(Ob(27, 0), true));  // the init call counts as the first
  for (int i = 2; i < 100; ++i) CHECK_FALSE(done.Update(Ob(27, 0), false));
  CHECK(done.Update(Ob(27, 0), false));  // call 100
  CHECK(done.Update(Ob(27, 0), false));

  CHECK_FALSE(done.Update(Ob(27, 0), true));
  for (int i = 0; i < 50; ++i) done.Update(Ob(27, 0), false);
  CHECK_FALSE(done.Update(Ob(27, 0, 0.8), false));  // not strictly above
  for (int i = 0; i < 200; ++i) CHECK_FALSE(done.Update(Ob(27, 0), false));
  // init restores the chance
  done.Update(Ob(27, 0), true);
  for (int i = 1; i < 99; ++i) done.Update(Ob(27, 0), false);
  CHECK(done.Update(Ob(27, 0), false));
}

TEST_CASE("ObstacleCompletion: entered (ob[26] < 0) and then nothing ahead (>= 5.1)") {
  ObstacleCompletion done;
  CHECK_FALSE(done.Update(Ob(28, 5.1), true));  // nothing ahead but never entered
  CHECK_FALSE(done.Update(Ob(28, 2.0), false));
  CHECK_FALSE(done.Update(Ob(28, 0.0), false));  // not strictly negative
  CHECK_FALSE(done.entered());
  CHECK_FALSE(done.Update(Ob(28, -0.1), false));
  CHECK(done.entered());
  CHECK_FALSE(done.Update(Ob(28, -1.7), false));
  CHECK_FALSE(done.Update(Ob(28, 5.0), false));
  CHECK(done.Update(Ob(28, 5.1), false));
  // init forgets the entry
  CHECK_FALSE(done.Update(Ob(28, 5.1), true));
}

}  // namespace
}  // namespace sb::tasks
