// jaco-toss's scripted toss (tasks/jaco_scripted_toss.h) and the curriculum it drives
// (demo_start_*): starts part-way along a scripted toss, drawn after the reference's reset.
#include <doctest/doctest.h>

#include "tasks/jaco_scripted_toss.h"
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

TEST_CASE("jaco-toss demo starts: reproducible by seed, and they start at the ball") {
  const int at_ball = testing::CountLateDemoStarts(
      "jaco-toss", 40, 5, 0.15,
      [](const Eigen::VectorXd& start) { return testing::HandObjectDistance(start) < 0.10; });
  CHECK(at_ball >= 4);
}

}  // namespace
}  // namespace sb::tasks
