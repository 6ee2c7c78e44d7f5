#pragma once
// A test-only environment with no physics: a point in the plane must reach a goal.
//   flat observation: joint = position (2) | goal = goal - position (2) | acc = last action (2)
//   action (2) clipped to [-1, 1]; position += step_size * action
//   reward = progress_weight * (previous distance - distance) - ctrl_weight |a|^2
//            + success_bonus on reaching the goal (distance < goal_radius), which terminates
//   truncated at max_episode_steps.
// The goal is drawn from the reset seed (uniform in [-1, 1]^2), so the seed fully determines an
// episode. The constructor's arguments make "different tasks" for the checkpoint tests.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/rng.h"
#include "env/env.h"
#include "env/validate.h"

namespace sb::rl::testing {

struct PointMassConfig {
  std::string task = "point-mass-reach";
  int max_episode_steps = 50;
  double step_size = 0.1;         // m per unit action per step
  double goal_radius = 0.1;       // m
  double progress_weight = 10.0;  // per m of progress
  double ctrl_weight = 0.01;
  double success_bonus = 1.0;
  bool include_acc = true;  // add the "acc" group (excluded from the policy by default)
  std::vector<env::NamedActionPrior> action_priors;  // base controllers it offers
};

class PointMassEnv final : public env::Env {
 public:
  explicit PointMassEnv(const PointMassConfig& config = {}) : config_(config) {
    spec_.task = config.task;
    spec_.robot = "point-mass";
    spec_.obs_groups = {{"joint", 0, 2}, {"goal", 2, 2}};
    if (config.include_acc) spec_.obs_groups.push_back({"acc", 4, 2});
    spec_.obs_dim = config.include_acc ? 6 : 4;
    spec_.act_dim = 2;
    spec_.max_episode_steps = config.max_episode_steps;
    spec_.dt = 0.05;
    spec_.action_priors = config.action_priors;
  }

  const env::EnvSpec& spec() const override { return spec_; }
  int elapsed_steps() const override { return steps_; }

  Eigen::VectorXd Reset(uint64_t seed) override {
    Rng rng(seed);
    goal_ = Eigen::Vector2d(rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0));
    pos_.setZero();
    last_action_.setZero();
    steps_ = 0;
    return Observation();
  }

  env::StepResult Step(const Eigen::VectorXd& action) override {
    env::ValidateAction(spec_.task, spec_.act_dim, action);
    const Eigen::Vector2d a = action.cwiseMax(-1.0).cwiseMin(1.0);
    const double before = (goal_ - pos_).norm();
    pos_ += config_.step_size * a;
    last_action_ = a;
    ++steps_;
    const double after = (goal_ - pos_).norm();
    env::StepResult r;
    const bool reached = after < config_.goal_radius;
    r.info.reward_terms = {{"progress", config_.progress_weight * (before - after)},
                           {"ctrl", -config_.ctrl_weight * a.squaredNorm()},
                           {"success", reached ? config_.success_bonus : 0.0}};
    for (const auto& [name, value] : r.info.reward_terms) r.reward += value;
    r.info.success = reached;
    r.terminated = reached;
    r.truncated = !reached && steps_ >= spec_.max_episode_steps;
    r.obs = Observation();
    return r;
  }

 private:
  Eigen::VectorXd Observation() const {
    Eigen::VectorXd obs(spec_.obs_dim);
    obs.segment<2>(0) = pos_;
    obs.segment<2>(2) = goal_ - pos_;
    if (config_.include_acc) obs.segment<2>(4) = last_action_;
    return obs;
  }

  PointMassConfig config_;
  env::EnvSpec spec_;
  Eigen::Vector2d pos_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_action_ = Eigen::Vector2d::Zero();
  int steps_ = 0;
};

}  // namespace sb::rl::testing
