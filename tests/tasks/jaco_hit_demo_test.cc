// jaco-hit's scripted hit (tasks/jaco_scripted_hit.h) and the curriculum it drives
// (demo_start_*): starts part-way along a scripted hit, drawn after the reference's reset; and
// the observation-only hit (tasks/jaco_stateless_hit.h), the residual policies' base.
#include <doctest/doctest.h>

#include "tasks/jaco_scripted_hit.h"
#include "tasks/jaco_stateless_hit.h"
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

TEST_CASE("stateless hit: a function of the observation alone, and it sends some to the target") {
  // measured 2 of seeds 1-10 at the target, every one touched at the hit height
  // (docs/tasks_jaco.md: the 100-episode rate)
  auto env = MakeTask("jaco-hit", testing::Options());
  const JacoKinematics kin(testing::Sim(*env).simulation().robot());
  const StatelessHit hit(kin), twin(kin);
  int hits = 0, touched = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    Eigen::VectorXd obs = env->Reset(seed);
    bool touch = false;
    for (bool done = false; !done;) {
      const Eigen::VectorXd a = hit.Act(obs);
      REQUIRE(a == twin.Act(obs));  // no state: a second instance acts the same
      REQUIRE(a == hit.Act(obs));   // and the same instance again
      CHECK(a.cwiseAbs().maxCoeff() <= 1.0);
      const env::StepResult r = env->Step(a);
      touch |= testing::Term(r, "hit") > 190.0;  // touched within 0.1 m of the hit height
      done = r.terminated || r.truncated;
      hits += done && r.info.success;
      obs = r.obs;
    }
    touched += touch;
  }
  CHECK(touched >= 8);
  CHECK(hits >= 1);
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
