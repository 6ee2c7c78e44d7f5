// jaco-hit's scripted hit (tasks/jaco_scripted_hit.h) and the curriculum it drives
// (demo_start_*): starts part-way along a scripted hit, drawn after the reference's reset.
#include <doctest/doctest.h>

#include "common/error.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted_hit.h"
#include "tasks/jaco_toss.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;
using testing::Sim;

double HandBallDistance(const Eigen::VectorXd& obs) {
  return (obs.segment<3>(9) - obs.segment<3>(36)).norm();
}

TEST_CASE("scripted hit: touches the falling ball at the hit height and sends some to the target") {
  // measured 4 of seeds 1-10 at the target (docs/tasks_jaco.md: about a third over 100
  // episodes); every episode that touches the ball does so within 0.1 m of 1 m
  auto env = MakeJacoHit(Options());
  const JacoKinematics kin(Sim(*env).simulation().robot());
  int hits = 0, touched = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    ScriptedHit hitter(kin);
    Eigen::VectorXd obs = env->Reset(seed);
    hitter.Reset(obs);
    for (int t = 0; t < env->spec().max_episode_steps; ++t) {
      const env::StepResult r = env->Step(hitter.Act(obs));
      obs = r.obs;
      for (const auto& [name, value] : r.info.reward_terms)
        if (name == "hit" && value != 0.0) {
          ++touched;
          CHECK(value > 190.0);  // 100 (1 - |z - 1|) + 100: the touch at the right height
        }
      if (r.terminated || r.truncated) {
        hits += r.info.success;
        break;
      }
    }
  }
  CHECK(touched >= 6);
  CHECK(hits >= 2);
}

TEST_CASE("jaco-hit demo starts: off by default, and zero steps leave the reference's reset") {
  testing::CheckDemoStartsOffKeepReference("jaco-hit");
}

TEST_CASE("jaco-hit demo starts: reproducible by seed, the late ones with the ball in the palm") {
  const std::string late = "demo_start_prob=1,demo_start_min_steps=55,demo_start_max_steps=55";
  auto a = MakeJacoHit(Options(late)), b = MakeJacoHit(Options(late));
  auto reference = MakeJacoHit(Options());
  int in_palm = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const Eigen::VectorXd start = a->Reset(seed);
    CHECK((start.array() == b->Reset(seed).array()).all());
    // the reference's start has the ball about 1.7 m above the hand
    CHECK(HandBallDistance(reference->Reset(seed)) > 1.0);
    if (HandBallDistance(start) < 0.12 && start[11] > 0.8) ++in_palm;
  }
  CHECK(in_palm >= 3);
}

TEST_CASE("jaco-hit demo starts: values outside their range are refused by name") {
  CHECK_THROWS_WITH_AS(MakeJacoHit(Options("demo_start_prob=1.5")),
                       doctest::Contains("demo_start_prob"), InputError);
  CHECK_THROWS_WITH_AS(MakeJacoHit(Options("demo_start_min_steps=5,demo_start_max_steps=4")),
                       doctest::Contains("demo_start_min_steps"), InputError);
}

}  // namespace
}  // namespace sb::tasks
