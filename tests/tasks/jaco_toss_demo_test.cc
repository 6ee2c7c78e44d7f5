// jaco-toss's scripted toss (tasks/jaco_scripted_toss.h) and the curriculum it drives
// (demo_start_*): starts part-way along a scripted toss, drawn after the reference's reset; and
// the observation-only toss (tasks/jaco_stateless_toss.h), the residual policies' base.
#include <doctest/doctest.h>

#include "tasks/jaco_scripted_toss.h"
#include "tasks/jaco_stateless_toss.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

TEST_CASE("scripted toss: picks the ball and tosses some to the apex and back over the start") {
  // measured 4 of seeds 1-10 (docs/tasks_jaco.md: the 100-episode rate); every episode picks
  // the ball (the pick term), and a success is the reference's whole rule
  testing::ScriptedEpisodes<ScriptedToss> scripted("jaco-toss");
  int picked = 0, tossed = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    double pick = 0.0;
    tossed += scripted
                  .Run(
                      seed,
                      [](const ScriptedToss&, const Eigen::VectorXd& obs) {
                        CHECK(testing::HandObjectDistance(obs) > 0.15);
                      },
                      [&](const env::StepResult& r) { pick += testing::Term(r, "pick"); })
                  .info.success;
    picked += pick > 0.0;
  }
  CHECK(picked >= 9);
  CHECK(tossed >= 2);
}

TEST_CASE("stateless toss: a function of the observation alone, and it tosses some to the box") {
  // measured 5 of seeds 1-10, every one released (docs/tasks_jaco.md: the 100-episode rate)
  auto env = MakeTask("jaco-toss", testing::Options());
  const JacoKinematics kin(testing::Sim(*env).simulation().robot());
  const StatelessToss toss(kin), twin(kin);
  int tossed = 0, released = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    Eigen::VectorXd obs = env->Reset(seed);
    bool flew = false;
    for (bool done = false; !done;) {
      StatelessToss::Phase phase;
      const Eigen::VectorXd a = toss.Act(obs, &phase);
      REQUIRE(a == twin.Act(obs));  // no state: a second instance acts the same
      REQUIRE(a == toss.Act(obs));  // and the same instance again
      CHECK(a.cwiseAbs().maxCoeff() <= 1.0);
      flew |= phase == StatelessToss::kFlight;
      const env::StepResult r = env->Step(a);
      done = r.terminated || r.truncated;
      tossed += done && r.info.success;
      obs = r.obs;
    }
    released += flew;
  }
  CHECK(released >= 8);
  CHECK(tossed >= 3);
}

TEST_CASE("jaco-toss demo starts: reproducible by seed, and they start at the ball") {
  const int at_ball = testing::CountLateDemoStarts(
      "jaco-toss", 40, 5, 0.15,
      [](const Eigen::VectorXd& start) { return testing::HandObjectDistance(start) < 0.10; });
  CHECK(at_ball >= 4);
}

}  // namespace
}  // namespace sb::tasks
