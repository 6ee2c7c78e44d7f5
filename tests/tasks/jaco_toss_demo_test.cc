// jaco-toss's scripted toss (tasks/jaco_scripted_toss.h) and the curriculum it drives
// (demo_start_*): starts part-way along a scripted toss, drawn after the reference's reset.
#include <doctest/doctest.h>

#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted_toss.h"
#include "tasks/jaco_toss.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;
using testing::Sim;

TEST_CASE("scripted toss: picks the ball and tosses some to the apex and back over the start") {
  // measured 4 of seeds 1-10 (docs/tasks_jaco.md: the 100-episode rate); every episode picks
  // the ball (the pick term), and a success is the reference's whole rule
  auto env = MakeJacoToss(Options());
  const JacoKinematics kin(Sim(*env).simulation().robot());
  int picked = 0, tossed = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    ScriptedToss toss(kin);
    const Eigen::VectorXd obs = env->Reset(seed);
    CHECK(testing::HandObjectDistance(obs) > 0.15);
    double pick = 0.0;
    tossed += testing::RunScripted(*env, toss, obs, [&](const env::StepResult& r) {
                pick += testing::Term(r, "pick");
              }).info.success;
    picked += pick > 0.0;
  }
  CHECK(picked >= 9);
  CHECK(tossed >= 2);
}

TEST_CASE("jaco-toss demo starts: off by default, and zero steps leave the reference's reset") {
  testing::CheckDemoStartsOffKeepReference("jaco-toss");
}

TEST_CASE("jaco-toss demo starts: reproducible by seed, and they start at the ball") {
  int at_ball = 0;
  for (const testing::DemoStartPair& p : testing::LateDemoStarts("jaco-toss", 40, 5)) {
    CHECK(testing::HandObjectDistance(p.reference) > 0.15);
    at_ball += testing::HandObjectDistance(p.start) < 0.10;
  }
  CHECK(at_ball >= 4);
}

TEST_CASE("jaco-toss demo starts: values outside their range are refused by name") {
  testing::CheckDemoStartKeysRefused("jaco-toss");
}

}  // namespace
}  // namespace sb::tasks
