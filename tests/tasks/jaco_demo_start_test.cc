// The Jaco primitives' curriculum over the reset distribution (demo_start_*): what its keys do
// alike in every primitive, then jaco-pick's starts part-way along the scripted pick, drawn after
// the reference's reset so that the reference stream is unchanged.
#include <doctest/doctest.h>

#include <cmath>

#include "tasks/jaco_pick.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;

// hand-box distance and box height of a reset, read from the 49-d observation (tasks.md 6)
struct Start {
  double distance, box_z;
};
Start Observed(const Eigen::VectorXd& obs) {
  return {(obs.segment<3>(9) - obs.segment<3>(46)).norm(), obs[11]};
}

// The primitives with a demonstration-start curriculum (tasks/jaco_config.h DemoStartConfig).
constexpr const char* kDemoTasks[] = {"jaco-pick", "jaco-catch", "jaco-toss", "jaco-hit"};

TEST_CASE("jaco demo starts: off by default, and zero steps leave the reference's reset") {
  for (const char* task : kDemoTasks) {
    CAPTURE(task);
    testing::CheckDemoStartsOffKeepReference(task);
  }
}

TEST_CASE("jaco demo starts: values outside their range are refused by name") {
  for (const char* task : kDemoTasks) {
    CAPTURE(task);
    testing::CheckDemoStartKeysRefused(task);
  }
}

TEST_CASE("jaco-pick demo starts: the scripted pick carries the start towards the grasp") {
  auto reference = kJacoPickTask.make(Options());
  auto demo = kJacoPickTask.make(Options("demo_start_prob=1,demo_start_max_steps=200"));
  double reference_distance = 0.0, demo_distance = 0.0;
  int held = 0;  // starts with the box in the hand and off the ground (tasks.md 7.1's test)
  const int seeds = 40;
  for (int seed = 1; seed <= seeds; ++seed) {
    reference_distance += Observed(reference->Reset(seed)).distance / seeds;
    const Start s = Observed(demo->Reset(seed));
    demo_distance += s.distance / seeds;
    held += s.distance < 0.06 && s.box_z > 0.05;
  }
  // the arm starts about 0.5 m from the box; the scripted pick lifts the box from about its 150th
  // step on
  CHECK(reference_distance > 0.3);
  CHECK(demo_distance < 0.7 * reference_distance);
  CHECK(held >= 3);
}

TEST_CASE("jaco-pick demo starts: a start in the hand is a fresh episode, not a windfall") {
  auto demo = kJacoPickTask.make(Options("demo_start_prob=1,demo_start_max_steps=200"));
  for (int seed = 1; seed <= 40; ++seed) {
    const Start s = Observed(demo->Reset(seed));
    if (!(s.distance < 0.06 && s.box_z > 0.05)) continue;
    // holding still: the first step counts as the first held step, with no guide term (the
    // guide is measured from the start's own distance and stops once picked)
    const env::StepResult r = demo->Step(Eigen::VectorXd::Zero(9));
    CHECK(r.info.success == false);
    CHECK(std::abs(testing::Term(r, "guide")) < 1e-12);
    return;
  }
  FAIL("no start with the box in the hand in 40 seeds");
}

TEST_CASE("jaco-pick demo starts: a raised minimum starts every episode later along the pick") {
  // with min = max every start is the same number of scripted steps in; later is nearer the box
  double near = 0.0, far = 0.0;
  auto late = kJacoPickTask.make(
      Options("demo_start_prob=1,demo_start_min_steps=120,demo_start_max_steps=120"));
  auto early = kJacoPickTask.make(
      Options("demo_start_prob=1,demo_start_min_steps=20,demo_start_max_steps=20"));
  for (int seed = 1; seed <= 10; ++seed) {
    near += Observed(late->Reset(seed)).distance / 10;
    far += Observed(early->Reset(seed)).distance / 10;
  }
  CHECK(near < 0.08);  // at the grasp (tasks.md 7.1's in-hand test is 0.06)
  CHECK(far > 2 * near);
}

}  // namespace
}  // namespace sb::tasks
