#pragma once
// Helpers for task tests: build tasks with overrides, run seeded episodes, hand-set states.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <doctest/doctest.h>
#include <Eigen/Core>

#include "common/error.h"
#include "common/rng.h"
#include "env/env.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/registry.h"
#include "tasks/task.h"

namespace sb::tasks::testing {

inline TaskOptions Options(const std::string& set = "", bool dense = false, bool randomize = true) {
  TaskOptions o;
  o.dense_reward = dense;
  o.randomize = randomize;
  if (!set.empty()) o.overrides = env::ParseConfigList(set, "test");
  return o;
}

inline SimulatedTask& Sim(env::Env& e) { return dynamic_cast<SimulatedTask&>(e); }

// Upright default pose at rootx = x, torso height h, forward speed vx.
inline void SetUpright(env::Env& e, double x, double h = 1.25, double vx = 0.0) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(9), v = Eigen::VectorXd::Zero(9);
  q[0] = x;
  q[1] = h;
  v[0] = vx;
  Sim(e).SetRobotState(q, v);
}

// Torso at (x, h) with both thighs swung back to horizontal (thigh joints -pi/2), so no part of
// the robot touches the floor at heights above 0.35 m.
inline void SetLegsBack(env::Env& e, double x, double h, double vx = 0.0) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(9), v = Eigen::VectorXd::Zero(9);
  q[0] = x;
  q[1] = h;
  q[3] = -M_PI / 2;
  q[6] = -M_PI / 2;
  v[0] = vx;
  Sim(e).SetRobotState(q, v);
}

struct Record {
  std::vector<Eigen::VectorXd> obs;
  std::vector<double> rewards;
  std::vector<bool> terminated, truncated, success;
};

// An episode under smooth random actions from `action_seed`, at most `max_steps` steps.
inline Record RunEpisode(env::Env& e, uint64_t seed, int max_steps, uint64_t action_seed = 7) {
  Record r;
  r.obs.push_back(e.Reset(seed));
  Rng rng(action_seed);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(e.spec().act_dim);
  for (int t = 0; t < max_steps; ++t) {
    for (int i = 0; i < a.size(); ++i) a[i] = 0.8 * a[i] + 0.2 * rng.Uniform(-1.0, 1.0);
    const env::StepResult s = e.Step(a);
    r.obs.push_back(s.obs);
    r.rewards.push_back(s.reward);
    r.terminated.push_back(s.terminated);
    r.truncated.push_back(s.truncated);
    r.success.push_back(s.info.success);
    if (s.terminated || s.truncated) break;
  }
  return r;
}

// A demonstration-start curriculum with no demonstration steps (demo_start_prob=1,
// demo_start_max_steps=0) resets `task` to the reference's observation, seed for seed, with the
// episode clock at zero.
inline void CheckZeroDemoStepsKeepReset(const std::string& task) {
  const auto reference = MakeTask(task, Options());
  const auto zero_steps = MakeTask(task, Options("demo_start_prob=1,demo_start_max_steps=0"));
  for (uint64_t seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    const Eigen::VectorXd a = reference->Reset(seed), b = zero_steps->Reset(seed);
    CHECK((a.array() == b.array()).all());
    CHECK(zero_steps->elapsed_steps() == 0);
  }
}

// demo_start_prob=0 leaves `task` the reference's, reset and steps alike, whatever the other
// demonstration-start keys say; and no demonstration steps leave its reset as well.
inline void CheckDemoStartsOffKeepReference(const std::string& task) {
  CheckZeroDemoStepsKeepReset(task);
  const auto reference = MakeTask(task, Options());
  const auto explicit_off = MakeTask(task, Options("demo_start_prob=0,demo_start_max_steps=60"));
  for (uint64_t seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    CHECK((reference->Reset(seed).array() == explicit_off->Reset(seed).array()).all());
    for (int t = 0; t < 20; ++t) {
      const Eigen::VectorXd act = Eigen::VectorXd::Constant(9, 0.1 * (t % 5) - 0.2);
      CHECK((reference->Step(act).obs.array() == explicit_off->Step(act).obs.array()).all());
    }
  }
}

// The hand-object distance of a Jaco observation (tasks.md 6): the object's position is
// obs[9..11], the hand's the last three numbers (49-d with rotations, 39-d without).
inline double HandObjectDistance(const Eigen::VectorXd& obs) {
  return (obs.segment<3>(9) - obs.tail<3>()).norm();
}

// Seeded episodes of `task` (default options), each under a fresh scripted Jaco controller Demo
// (Reset(obs), Act(obs)) planned on the kinematics of the task's robot.
template <class Demo>
class ScriptedEpisodes {
 public:
  explicit ScriptedEpisodes(const std::string& task)
      : env_(MakeTask(task, Options())), kin_(Sim(*env_).simulation().robot()) {}

  // The episode of `seed` to its end or the task's limit: `on_start(demo, obs)` sees the
  // controller after its Reset on the reset observation, `on_step(r)` every step. The last step.
  template <class OnStart, class OnStep>
  env::StepResult Run(uint64_t seed, OnStart&& on_start, OnStep&& on_step) {
    Demo demo(kin_);
    Eigen::VectorXd obs = env_->Reset(seed);
    demo.Reset(obs);
    on_start(std::as_const(demo), std::as_const(obs));
    env::StepResult r;
    for (int t = 0; t < env_->spec().max_episode_steps; ++t) {
      r = env_->Step(demo.Act(obs));
      obs = r.obs;
      on_step(r);
      if (r.terminated || r.truncated) break;
    }
    return r;
  }

 private:
  std::unique_ptr<env::Env> env_;
  JacoKinematics kin_;
};

// Of seeds 1..seeds, the resets of `task` that start `steps` demonstration steps along and
// satisfy `near(start)`. Each start is checked to be reproducible by seed (a second task, reset
// with the same seed, observes the same), and the reference's reset of that seed to have the
// object farther than `reference_distance` from the hand.
template <class Near>
int CountLateDemoStarts(const std::string& task, int steps, int seeds, double reference_distance,
                        Near&& near) {
  const std::string n = std::to_string(steps);
  const std::string late =
      "demo_start_prob=1,demo_start_min_steps=" + n + ",demo_start_max_steps=" + n;
  const auto a = MakeTask(task, Options(late)), b = MakeTask(task, Options(late));
  const auto reference = MakeTask(task, Options());
  int count = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    CAPTURE(seed);
    const Eigen::VectorXd start = a->Reset(seed);
    CHECK((start.array() == b->Reset(seed).array()).all());
    CHECK(HandObjectDistance(reference->Reset(seed)) > reference_distance);
    count += near(start);
  }
  return count;
}

// The demonstration-start keys out of their range are refused by name, with InputError.
inline void CheckDemoStartKeysRefused(const std::string& task) {
  for (const char* bad : {"demo_start_prob=1.5", "demo_start_prob=-0.1"})
    CHECK_THROWS_WITH_AS(MakeTask(task, Options(bad)), doctest::Contains("demo_start_prob"),
                         InputError);
  for (const char* bad : {"demo_start_max_steps=-1", "demo_start_min_steps=-1",
                          "demo_start_min_steps=50,demo_start_max_steps=40"})
    CHECK_THROWS_WITH_AS(MakeTask(task, Options(bad)), doctest::Contains("demo_start_m"),
                         InputError);
}

inline double Term(const env::StepResult& r, const std::string& name) {
  for (const auto& [n, v] : r.info.reward_terms)
    if (n == name) return v;
  throw std::runtime_error("no reward term '" + name + "'");
}

// The step's reward against terms the test computed itself, on a hand-set state: each listed
// term to rounding, every other term exactly 0, and the reward to the sum of the listed values
// (an independent sum, not the code's own SumInOrder of its terms).
inline void CheckRewardIs(const env::StepResult& r,
                          const std::vector<std::pair<std::string, double>>& expected) {
  double sum = 0.0;
  for (const auto& [name, value] : expected) {
    CAPTURE(name);
    CHECK(Term(r, name) == doctest::Approx(value));
    sum += value;
  }
  for (const auto& [name, value] : r.info.reward_terms) {
    bool listed = false;
    for (const auto& e : expected) listed = listed || e.first == name;
    CAPTURE(name);
    if (!listed) CHECK(value == 0.0);
  }
  CHECK(r.reward == doctest::Approx(sum));
}

}  // namespace sb::tasks::testing
