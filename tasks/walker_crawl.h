#pragma once
// Walker2dCrawl-v1 (tasks.md 4.5): move forward under a 12 m ceiling whose underside is at 0.9 m.
#include <memory>

#include "env/env.h"
#include "tasks/task.h"

namespace sb::tasks {

struct WalkerCrawlConfig {
  double x_vel_reward = 2.0;        // weight of vclip(v) (per m/s)
  double alive_reward = 1.0;        // per step
  double angle_reward = 0.1;        // weight of cos(pitch)
  double foot_reward = 0.01;        // weight of the ankle angular speed penalty (per rad/s)
  double collision_penalty = 10.0;  // on a ceiling contact
  double ctrl_reward = 1e-3;        // weight of -sum(a^2)
  double x_vel_limit = 3.0;         // m/s, peak of vclip
  double ceil_height = 1.0;         // m, ceiling centre height (underside 0.9 m)
  double ceil_start = 2.0;          // m, x where the ceiling begins (it is 12 m long)
  bool done_when_collide = true;    // a ceiling contact terminates
  double apply_force = 300.0;       // N and N*m, bound of each random wrench component
  double prob_apply_force = 0.2;    // per step
  int random_steps = 5;             // random-action steps at reset
  double init_randomness = 0.01;    // U(+-r) on qpos and qvel at reset
  double min_height = 0.3;          // m, terminated below
  int max_episode_steps = 1000;

  template <class V>
  void Visit(V& v) {
    v("x_vel_reward", x_vel_reward, "weight of vclip(v), per m/s");
    v("alive_reward", alive_reward, "reward per step");
    v("angle_reward", angle_reward, "weight of cos(pitch)");
    v("foot_reward", foot_reward, "weight of -(|ankle rates|), per rad/s");
    v("collision_penalty", collision_penalty, "on a ceiling contact");
    v("ctrl_reward", ctrl_reward, "weight of -sum(a^2) on the raw action");
    v("x_vel_limit", x_vel_limit, "m/s, peak of vclip");
    v("ceil_height", ceil_height, "m, ceiling centre height");
    v("ceil_start", ceil_start, "m, x where the ceiling begins");
    v("done_when_collide", done_when_collide, "a ceiling contact terminates");
    v("apply_force", apply_force, "N | N*m, bound of each random wrench component");
    v("prob_apply_force", prob_apply_force, "probability of a random wrench per step");
    v("random_steps", random_steps, "random-action steps at reset");
    v("init_randomness", init_randomness, "U(+-r) noise on qpos and qvel at reset");
    v("min_height", min_height, "m, terminated when the torso is below");
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
  }
};

env::EnvSpec WalkerCrawlSpec(const TaskOptions& options);
std::unique_ptr<env::Env> MakeWalkerCrawl(const TaskOptions& options);

}  // namespace sb::tasks
