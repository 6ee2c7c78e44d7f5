// jaco-hit's scripted hit (tasks/jaco_scripted_hit.h) and the curriculum it drives
// (demo_start_*): starts part-way along a scripted hit, drawn after the reference's reset.
#include <doctest/doctest.h>

#include "tasks/jaco_scripted_hit.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

TEST_CASE("scripted hit: touches the falling ball at the hit height and sends some to the target") {
  // measured 4 of seeds 1-10 at the target (docs/tasks_jaco.md: about a third over 100
  // episodes); every episode that touches the ball does so within 0.1 m of 1 m
  testing::ScriptedEpisodes<ScriptedHit> scripted("jaco-hit");
  int hits = 0, touched = 0;
  for (int seed = 1; seed <= 10; ++seed)
    hits += scripted
                .Run(
                    seed, [](const ScriptedHit&, const Eigen::VectorXd&) {},
                    [&](const env::StepResult& r) {
                      const double hit = testing::Term(r, "hit");
                      if (hit == 0.0) return;
                      ++touched;
                      CHECK(hit > 190.0);  // 100 (1 - |z - 1|) + 100: the touch at the right height
                    })
                .info.success;
  CHECK(touched >= 6);
  CHECK(hits >= 2);
}

TEST_CASE("jaco-hit demo starts: reproducible by seed, the late ones with the ball in the palm") {
  // the reference's start has the ball about 1.7 m above the hand
  const int in_palm =
      testing::CountLateDemoStarts("jaco-hit", 55, 6, 1.0, [](const Eigen::VectorXd& start) {
        return testing::HandObjectDistance(start) < 0.12 && start[11] > 0.8;
      });
  CHECK(in_palm >= 3);
}

}  // namespace
}  // namespace sb::tasks
