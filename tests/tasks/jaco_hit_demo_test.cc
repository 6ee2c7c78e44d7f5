// jaco-hit's scripted hit (tasks/jaco_scripted_hit.h) and the curriculum it drives
// (demo_start_*): starts part-way along a scripted hit, drawn after the reference's reset.
#include <doctest/doctest.h>

#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted_hit.h"
#include "tasks/jaco_toss.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;
using testing::Sim;

TEST_CASE("scripted hit: touches the falling ball at the hit height and sends some to the target") {
  // measured 4 of seeds 1-10 at the target (docs/tasks_jaco.md: about a third over 100
  // episodes); every episode that touches the ball does so within 0.1 m of 1 m
  auto env = MakeJacoHit(Options());
  const JacoKinematics kin(Sim(*env).simulation().robot());
  int hits = 0, touched = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    ScriptedHit hitter(kin);
    const env::StepResult last =
        testing::RunScripted(*env, hitter, env->Reset(seed), [&](const env::StepResult& r) {
          const double hit = testing::Term(r, "hit");
          if (hit == 0.0) return;
          ++touched;
          CHECK(hit > 190.0);  // 100 (1 - |z - 1|) + 100: the touch at the right height
        });
    hits += last.info.success;
  }
  CHECK(touched >= 6);
  CHECK(hits >= 2);
}

TEST_CASE("jaco-hit demo starts: off by default, and zero steps leave the reference's reset") {
  testing::CheckDemoStartsOffKeepReference("jaco-hit");
}

TEST_CASE("jaco-hit demo starts: reproducible by seed, the late ones with the ball in the palm") {
  int in_palm = 0;
  for (const testing::DemoStartPair& p : testing::LateDemoStarts("jaco-hit", 55, 6)) {
    // the reference's start has the ball about 1.7 m above the hand
    CHECK(testing::HandObjectDistance(p.reference) > 1.0);
    if (testing::HandObjectDistance(p.start) < 0.12 && p.start[11] > 0.8) ++in_palm;
  }
  CHECK(in_palm >= 3);
}

TEST_CASE("jaco-hit demo starts: values outside their range are refused by name") {
  testing::CheckDemoStartKeysRefused("jaco-hit");
}

}  // namespace
}  // namespace sb::tasks
