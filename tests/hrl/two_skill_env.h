#pragma once
// A made-for-tests complex task with two scripted primitives whose initiation sets do not meet.
//
// A point in the plane, no physics: position += step * clip(a, -1, 1) (step 0.25).
//   observation: pos (x, y) -> [0:2] | acc = the last clipped action -> [2:4]
//   start: (0, U(-0.1, 0.1))
//   a corridor: once x >= 2, |y| must stay <= 0.15 (else terminated, a collision);
//   x >= 3: success (info.success, reward 1, terminated); |y| > 2 or x < -1: terminated;
//   truncated after 80 steps.
// Primitives (meta rule: "reach" first, then "pass"):
//   reach: a = (1, clip(4 (0.5 - y), -1, 1)); completes at x >= 1, so it ends near y = 0.5;
//   pass:  a = (1, 0); completes at x >= 3. It only works from |y| <= 0.15.
// So "reach" then "pass" back to back always collides, and a transition policy has to bring y
// down to the corridor (2 or more steps) before x reaches 2, and then stop.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/rng.h"
#include "env/env.h"
#include "env/validate.h"
#include "hrl/composite_primitive.h"
#include "hrl/hrl_trainer.h"

namespace sb::hrl::testing {

inline env::EnvSpec TwoSkillPrimitiveSpec(const std::string& name) {
  env::EnvSpec s;
  s.task = name;
  s.robot = "point";
  s.obs_groups = {{"pos", 0, 2}, {"acc", 2, 2}};
  s.obs_dim = 4;
  s.act_dim = 2;
  s.max_episode_steps = 80;
  return s;
}

class TwoSkillEnv final : public env::ComplexEnv {
 public:
  static constexpr double kStep = 0.25;
  static constexpr double kCorridorX = 2.0, kCorridorHalfWidth = 0.15, kGoalX = 3.0;
  static constexpr double kReachEndX = 1.0;

  TwoSkillEnv() {
    spec_ = TwoSkillPrimitiveSpec("two-skill");
    spec_.primitives = {"reach", "pass"};
  }
  const env::EnvSpec& spec() const override { return spec_; }
  int elapsed_steps() const override { return steps_; }

  Eigen::VectorXd Reset(uint64_t seed) override {
    Rng rng(seed);
    pos_ = Eigen::Vector2d(0.0, rng.Uniform(-0.1, 0.1));
    last_.setZero();
    steps_ = 0;
    return Obs();
  }

  env::StepResult Step(const Eigen::VectorXd& action) override {
    env::ValidateAction(spec_.task, spec_.act_dim, action);
    last_ = action.cwiseMax(-1.0).cwiseMin(1.0);
    pos_ += kStep * last_;
    ++steps_;
    env::StepResult r;
    const bool goal = pos_.x() >= kGoalX;
    const bool collided = pos_.x() >= kCorridorX && std::abs(pos_.y()) > kCorridorHalfWidth;
    const bool out = std::abs(pos_.y()) > 2.0 || pos_.x() < -1.0;
    r.info.success = goal && !collided;
    r.reward = r.info.success ? 1.0 : 0.0;
    r.info.reward_terms = {{"subgoal", r.reward}};
    r.terminated = goal || collided || out;
    r.truncated = !r.terminated && steps_ >= spec_.max_episode_steps;
    r.obs = Obs();
    return r;
  }

  int NextPrimitive(const Eigen::VectorXd& obs, int prev) override { return prev < 0 ? 0 : 1; }
  bool PrimitiveDone(int p, const Eigen::VectorXd& obs, bool init) override {
    if (init) return false;
    return p == 0 ? obs[0] >= kReachEndX : obs[0] >= kGoalX;
  }

 private:
  Eigen::VectorXd Obs() const {
    Eigen::VectorXd o(4);
    o << pos_, last_;
    return o;
  }
  env::EnvSpec spec_;
  Eigen::Vector2d pos_{0, 0}, last_{0, 0};
  int steps_ = 0;
};

// The two scripted controllers.
class ScriptedPrimitive final : public Primitive {
 public:
  explicit ScriptedPrimitive(bool reach)
      : reach_(reach), spec_(TwoSkillPrimitiveSpec(reach ? "reach" : "pass")) {}
  const env::EnvSpec& spec() const override { return spec_; }
  void Reset() override { ++resets; }
  void Act(const Eigen::VectorXd& obs, Eigen::Ref<Eigen::VectorXd> action) override {
    action[0] = 1.0;
    action[1] = reach_ ? std::clamp(4.0 * (0.5 - obs[1]), -1.0, 1.0) : 0.0;
  }
  int resets = 0;

 private:
  bool reach_;
  env::EnvSpec spec_;
};

inline CompositeWorkerParts MakeTwoSkillParts() {
  CompositeWorkerParts parts;
  parts.env = std::make_unique<TwoSkillEnv>();
  parts.primitives.push_back(std::make_unique<ScriptedPrimitive>(true));
  parts.primitives.push_back(std::make_unique<ScriptedPrimitive>(false));
  return parts;
}

// "pass"'s initiation set, as its own training would give it: positions where it starts and
// succeeds (x in [1, 1.5], |y| <= 0.1), with varied last actions.
inline Eigen::MatrixXd PassInitiationSet(int n, uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd s(4, n);
  for (int j = 0; j < n; ++j)
    s.col(j) << rng.Uniform(1.0, 1.5), rng.Uniform(-0.1, 0.1), rng.Uniform(-1, 1),
        rng.Uniform(-1, 1);
  return s;
}

}  // namespace sb::hrl::testing
