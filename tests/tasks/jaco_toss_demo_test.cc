// jaco-toss's scripted toss (tasks/jaco_scripted_toss.h) and the curriculum it drives
// (demo_start_*): starts part-way along a scripted toss, drawn after the reference's reset.
#include <doctest/doctest.h>

#include "common/error.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted_toss.h"
#include "tasks/jaco_toss.h"
#include "tests/tasks/task_test_util.h"

namespace sb::tasks {
namespace {

using testing::Options;
using testing::Sim;

double HandBallDistance(const Eigen::VectorXd& obs) {
  return (obs.segment<3>(9) - obs.segment<3>(36)).norm();
}

TEST_CASE("scripted toss: picks the ball and tosses some to the apex and back over the start") {
  // measured 4 of seeds 1-10 (docs/tasks_jaco.md: the 100-episode rate); every episode picks
  // the ball (the pick term), and a success is the reference's whole rule
  auto env = MakeJacoToss(Options());
  const JacoKinematics kin(Sim(*env).simulation().robot());
  int picked = 0, tossed = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    ScriptedToss toss(kin);
    Eigen::VectorXd obs = env->Reset(seed);
    toss.Reset(obs);
    CHECK(HandBallDistance(obs) > 0.15);
    double pick = 0.0;
    for (int t = 0; t < env->spec().max_episode_steps; ++t) {
      const env::StepResult r = env->Step(toss.Act(obs));
      obs = r.obs;
      for (const auto& [name, value] : r.info.reward_terms)
        if (name == "pick") pick += value;
      if (r.terminated || r.truncated) {
        tossed += r.info.success;
        break;
      }
    }
    picked += pick > 0.0;
  }
  CHECK(picked >= 9);
  CHECK(tossed >= 2);
}

TEST_CASE("jaco-toss demo starts: off by default, and zero steps leave the reference's reset") {
  testing::CheckDemoStartsOffKeepReference("jaco-toss");
}

TEST_CASE("jaco-toss demo starts: reproducible by seed, and they start at the ball") {
  const std::string late = "demo_start_prob=1,demo_start_min_steps=40,demo_start_max_steps=40";
  auto a = MakeJacoToss(Options(late)), b = MakeJacoToss(Options(late));
  auto reference = MakeJacoToss(Options());
  int at_ball = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const Eigen::VectorXd start = a->Reset(seed);
    CHECK((start.array() == b->Reset(seed).array()).all());
    CHECK(HandBallDistance(reference->Reset(seed)) > 0.15);
    at_ball += HandBallDistance(start) < 0.10;
  }
  CHECK(at_ball >= 4);
}

TEST_CASE("jaco-toss demo starts: values outside their range are refused by name") {
  CHECK_THROWS_WITH_AS(MakeJacoToss(Options("demo_start_prob=-1")),
                       doctest::Contains("demo_start_prob"), InputError);
  CHECK_THROWS_WITH_AS(MakeJacoToss(Options("demo_start_min_steps=-1")),
                       doctest::Contains("demo_start_min_steps"), InputError);
}

}  // namespace
}  // namespace sb::tasks
