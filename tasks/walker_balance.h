#pragma once
// Walker2dBalance-v1 (tasks.md 4.3): stand still and upright under strong random pushes.
#include <memory>

#include "env/env.h"
#include "tasks/task.h"

namespace sb::tasks {

struct WalkerBalanceConfig {
  double x_vel_reward = 1.0;      // weight of -|v| (per m/s)
  double alive_reward = 1.0;      // per step
  double angle_reward = 0.1;      // weight of cos(pitch)
  double foot_reward = 0.0;       // weight of the ankle angular speed penalty (per rad/s)
  double height_reward = 0.5;     // weight of -|1.1 - delta_h| (per m)
  double ctrl_reward = 1e-3;      // weight of -sum(a^2)
  double apply_force = 400.0;     // N and N*m, bound of each random wrench component
  double prob_apply_force = 0.1;  // per step
  int random_steps = 10;          // random-action steps at reset
  double init_randomness = 0.01;  // U(+-r) on qpos and qvel at reset
  double min_height = 0.8;        // m, terminated below
  int max_episode_steps = 1000;

  template <class V>
  void Visit(V& v) {
    v("x_vel_reward", x_vel_reward, "weight of -|v|, per m/s");
    v("alive_reward", alive_reward, "reward per step");
    v("angle_reward", angle_reward, "weight of cos(pitch)");
    v("foot_reward", foot_reward, "weight of -(|ankle rates|), per rad/s");
    v("height_reward", height_reward, "weight of -|1.1 - delta_h|, per m");
    v("ctrl_reward", ctrl_reward, "weight of -sum(a^2) on the raw action");
    v("apply_force", apply_force, "N | N*m, bound of each random wrench component");
    v("prob_apply_force", prob_apply_force, "probability of a push per step");
    v("random_steps", random_steps, "random-action steps at reset");
    v("init_randomness", init_randomness, "U(+-r) noise on qpos and qvel at reset");
    v("min_height", min_height, "m, terminated when the torso is below");
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
  }
};

env::EnvSpec WalkerBalanceSpec(const TaskOptions& options);
std::unique_ptr<env::Env> MakeWalkerBalance(const TaskOptions& options);

}  // namespace sb::tasks
