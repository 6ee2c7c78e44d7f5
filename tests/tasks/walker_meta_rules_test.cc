// The complex tasks' meta-policy rules (get_next_primitive; tasks.md 4.6-4.8) on constructed
// sequences, then driven through the envs.
#include <doctest/doctest.h>

#include "common/error.h"
#include "tasks/walker_hurdle.h"
#include "tasks/walker_obstacle_course.h"
#include "tasks/walker_patrol.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

TEST_CASE("Patrol rule: forward or backward by direction, balance once after each turn") {
  bool balance_period = false;
  CHECK(PatrolNextPrimitive(+1, true, &balance_period) == kPatrolForward);
  CHECK(PatrolNextPrimitive(-1, true, &balance_period) == kPatrolBackward);
  balance_period = true;  // a turn happened
  CHECK(PatrolNextPrimitive(-1, true, &balance_period) == kPatrolBalance);
  CHECK_FALSE(balance_period);
  CHECK(PatrolNextPrimitive(-1, true, &balance_period) == kPatrolBackward);
  balance_period = true;
  CHECK(PatrolNextPrimitive(+1, false, &balance_period) == kPatrolForward);
}

TEST_CASE("Hurdle rule: forward on every stage change (and at the start), else jump") {
  int last = -1;
  const int stages[] = {0, 0, 0, 1, 1, 2, 2, 2, 5};
  const int expect[] = {kHurdleForward, kHurdleJump, kHurdleJump, kHurdleForward, kHurdleJump,
                        kHurdleForward, kHurdleJump, kHurdleJump, kHurdleForward};
  for (int i = 0; i < 9; ++i) CHECK(HurdleNextPrimitive(stages[i], &last) == expect[i]);
}

TEST_CASE("ObstacleCourse rule: forward on change, then jump for a curb and crawl for a ceiling") {
  int last = -1;
  CHECK(ObstacleCourseNextPrimitive(0, ObstacleKind::kCeiling, &last) == kCourseForward);
  CHECK(ObstacleCourseNextPrimitive(0, ObstacleKind::kCeiling, &last) == kCourseCrawl);
  CHECK(ObstacleCourseNextPrimitive(1, ObstacleKind::kCurb, &last) == kCourseForward);
  CHECK(ObstacleCourseNextPrimitive(1, ObstacleKind::kCurb, &last) == kCourseJump);
}

TEST_CASE("ObstacleKindsFromPermutation: positions 3 and 4 become ceilings") {
  const auto kinds = ObstacleKindsFromPermutation({4, 0, 2, 1, 3});
  CHECK(kinds[0] == ObstacleKind::kCurb);
  CHECK(kinds[1] == ObstacleKind::kCeiling);
  CHECK(kinds[2] == ObstacleKind::kCurb);
  CHECK(kinds[3] == ObstacleKind::kCeiling);
  CHECK(kinds[4] == ObstacleKind::kCurb);
}

TEST_CASE("walker-patrol env: sequence forward, balance, backward across a turn") {
  auto e = kWalkerPatrolTask.make(testing::Options("", false, false));  // starts forward at x = -2
  Eigen::VectorXd obs = e->Reset(0);
  CHECK(obs[26] == doctest::Approx(4.0));  // distance = 2 - (-2)
  CHECK(e->NextPrimitive(obs, -1) == kPatrolForward);
  CHECK_FALSE(e->PrimitiveDone(kPatrolForward, obs, true));
  testing::SetUpright(*e, 1.99, 1.25, 3.0);
  const env::StepResult r = e->Step(Eigen::VectorXd::Zero(6));
  CHECK(r.info.success);
  CHECK(r.reward == 1.0);
  CHECK_FALSE(r.terminated);
  CHECK(r.obs[26] < -3.9);  // now heading to -2
  CHECK(e->NextPrimitive(r.obs, kPatrolForward) == kPatrolBalance);
  CHECK(e->NextPrimitive(r.obs, kPatrolBalance) == kPatrolBackward);
}

TEST_CASE("walker-hurdle env: forward at the start, jump once the stage is unchanged") {
  auto e = kWalkerHurdleTask.make(testing::Options("", false, false));
  const Eigen::VectorXd obs = e->Reset(0);
  CHECK(e->NextPrimitive(obs, -1) == kHurdleForward);
  CHECK(e->NextPrimitive(obs, kHurdleForward) == kHurdleJump);
  CHECK_THROWS_AS(e->PrimitiveDone(2, obs, true), LogicError);
}

}  // namespace
}  // namespace sb::tasks
