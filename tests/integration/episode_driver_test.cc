#include "app/episode_driver.h"

#include <doctest/doctest.h>

#include "common/error.h"
#include "common/rng.h"
#include "tasks/registry.h"

namespace sb::app {
namespace {

tasks::TaskOptions NoNoise(std::vector<env::ConfigOverride> overrides = {}) {
  tasks::TaskOptions o;
  o.randomize = false;
  o.overrides = std::move(overrides);
  return o;
}

TEST_CASE("a primitive task is annotated with its own name, never as a transition") {
  FixedPolicyDriver driver(tasks::MakeTask("walker-forward", NoNoise()), FixedPolicy::kZero);
  driver.Reset(0);
  for (int i = 0; i < 20; ++i) {
    CHECK(driver.annotation() == StepAnnotation{"walker-forward", false, std::nullopt});
    driver.Step();
  }
  CHECK(driver.elapsed_steps() == 20);
}

TEST_CASE("the random policy draws the stream `skillbridge rollout` draws") {
  auto env = tasks::MakeTask("walker-backward");
  FixedPolicyDriver driver(tasks::MakeTask("walker-backward"), FixedPolicy::kRandom);
  for (uint64_t seed : {0u, 3u}) {
    driver.Reset(seed);
    env->Reset(seed);
    Rng rng(MixSeed(seed, 0x5eed));
    Eigen::VectorXd a(env->spec().act_dim);
    for (int i = 0; i < 40; ++i) {
      for (int k = 0; k < a.size(); ++k)
        a[k] = rng.Uniform(env->spec().act_low, env->spec().act_high);
      const env::StepResult want = env->Step(a);
      const env::StepResult got = driver.Step();
      REQUIRE(got.reward == want.reward);
      REQUIRE(got.obs == want.obs);
      if (want.terminated || want.truncated) break;
    }
  }
}

// The composite rollout of algorithms.md 5.2 written out against the ComplexEnv interface, to
// compare with the driver: the primitive acting at every step.
std::vector<int> ReferenceSequence(env::ComplexEnv* env, uint64_t seed, int max_steps) {
  std::vector<int> acting;
  Eigen::VectorXd ob = env->Reset(seed);
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(env->spec().act_dim);
  int cur = -1;
  bool done = false;
  while (!done && static_cast<int>(acting.size()) < max_steps) {
    const int prev = cur;
    const int next = env->NextPrimitive(ob, prev);
    cur = next >= 0 ? next : prev;
    env->PrimitiveDone(cur, ob, true);
    while (!done && static_cast<int>(acting.size()) < max_steps) {
      acting.push_back(cur);
      const env::StepResult r = env->Step(zero);
      ob = r.obs;
      done = r.terminated || r.truncated;
      if (env->PrimitiveDone(cur, ob, false) || (done && r.info.success)) break;
    }
  }
  return acting;
}

TEST_CASE("complex tasks: the driver sequences primitives as the composite rollout does") {
  struct Case {
    const char* task;
    std::vector<env::ConfigOverride> overrides;
  };
  // the first obstacle in sight from the start, so that a zero action meets a completion test;
  // Patrol heading backwards first
  const std::vector<Case> cases = {{"walker-hurdle", {{"first_curb_x", "3.5", "test", 0}}},
                                   {"walker-obstacle-course", {{"first_slot_x", "2.5", "test", 0}}},
                                   {"walker-patrol", {{"forward_first", "false", "test", 0}}}};
  for (const Case& k : cases) {
    CAPTURE(k.task);
    auto reference = tasks::MakeComplexTask(k.task, NoNoise(k.overrides));
    const std::vector<int> want = ReferenceSequence(reference.get(), 0, 300);
    FixedPolicyDriver driver(tasks::MakeTask(k.task, NoNoise(k.overrides)), FixedPolicy::kZero);
    driver.Reset(0);
    const auto& names = driver.spec().primitives;
    std::vector<int> got;
    while (static_cast<int>(got.size()) < 300) {
      const std::string& name = driver.annotation().controller;
      got.push_back(static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin()));
      const env::StepResult r = driver.Step();
      if (r.terminated || r.truncated) break;
    }
    CHECK(got == want);
    CHECK(got.front() == (k.task == std::string("walker-patrol") ? 1 : 0));  // backward | forward
    if (k.task != std::string("walker-patrol")) CHECK(got[1] == 1);          // jump after one step
  }
}

TEST_CASE("walker-hurdle with a curb in sight: forward first, jump from the first step") {
  FixedPolicyDriver driver(
      tasks::MakeTask("walker-hurdle", NoNoise({{"first_curb_x", "3.5", "test", 0}})),
      FixedPolicy::kZero);
  driver.Reset(0);
  CHECK(driver.annotation().controller == "walker-forward");
  driver.Step();
  CHECK(driver.annotation().controller == "walker-jump");
}

TEST_CASE("--policy words") {
  CHECK(ParseFixedPolicy("zero") == FixedPolicy::kZero);
  CHECK(ParseFixedPolicy("random") == FixedPolicy::kRandom);
  CHECK_THROWS_WITH_AS(ParseFixedPolicy("ppo"), doctest::Contains("--policy: value 'ppo'"),
                       InputError);
}

}  // namespace
}  // namespace sb::app
