#pragma once
// JacoPick-v1 (tasks.md 7.1) and JacoKeepPick-v1 (7.5, "jaco-repetitive-pick"): pick the cube
// off the table and hold it; the complex task picks five cubes that reappear after each pick.
#include <memory>

#include "env/env.h"
#include "tasks/task.h"

namespace sb::tasks {

struct JacoPickConfig {
  double pick_reward = 100.0;     // per m of new box height, up to 0.3 m
  double hold_reward = 2.0;       // weight of (1 - |(x0, y0, 0.3) - box|) while held
  double guide_reward = 2.0;      // per m of hand-box approach before the pick
  double success_reward = 1.0;    // times (200 - t) at success
  double ctrl_reward = 1e-4;      // weight of -|a|^2 (and its square of the qvel/qacc means)
  double init_randomness = 0.01;  // U(+-r) on qpos, qvel and the box quaternion/velocity
  int random_steps = 10;          // random-action steps at reset
  int hold_duration = 50;         // held steps for success
  int max_episode_steps = 200;
  // A curriculum over the reset distribution (not the reference's; 0 = off): this share of
  // resets then runs the scripted pick (tasks/jaco_scripted_pick.h) for U{min..max} env steps,
  // and the episode starts there, its counters afresh (docs/tasks_jaco.md, "Demonstration
  // starts"). Raising min first and lowering it stage by stage is a reverse curriculum.
  double demo_start_prob = 0.0;
  int demo_start_min_steps = 0;
  int demo_start_max_steps = 200;

  template <class V>
  void Visit(V& v) {
    v("pick_reward", pick_reward, "per m of new box height, up to 0.3 m");
    v("hold_reward", hold_reward, "weight of (1 - |target - box|) while held");
    v("guide_reward", guide_reward, "per m of hand-box approach before the pick");
    v("success_reward", success_reward, "times (200 - t) at success");
    v("ctrl_reward", ctrl_reward, "weight of -|a|^2 on the raw action");
    v("init_randomness", init_randomness, "U(+-r) reset noise");
    v("random_steps", random_steps, "random-action steps at reset");
    v("hold_duration", hold_duration, "held steps for success");
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
    v("demo_start_prob", demo_start_prob,
      "curriculum: share of resets that start along the scripted pick (0: the reference's)");
    v("demo_start_min_steps", demo_start_min_steps,
      "curriculum: fewest scripted-pick steps before such a start");
    v("demo_start_max_steps", demo_start_max_steps,
      "curriculum: most scripted-pick steps before such a start, U{min..max}");
  }
};

struct JacoKeepPickConfig {
  double pick_reward = 100.0;
  double hold_reward = 2.0;
  double guide_reward = 2.0;
  double success_reward = 1.0;
  double ctrl_reward = 1e-4;
  double init_randomness = 0.005;  // U(+-r) reset noise (and on each new box)
  int hold_duration = 50;          // held steps per pick
  int box_time_limit = 200;        // env steps per box before the episode ends
  int max_success = 5;             // picks that end the episode
  int max_episode_steps = 1000;

  template <class V>
  void Visit(V& v) {
    v("pick_reward", pick_reward, "per m of new box height, up to 0.3 m (dense)");
    v("hold_reward", hold_reward, "weight of (1 - |target - box|) while held (dense)");
    v("guide_reward", guide_reward, "per m of hand-box approach before the pick (dense)");
    v("success_reward", success_reward, "times (200 - t) per pick (dense)");
    v("ctrl_reward", ctrl_reward, "weight of -|a|^2 on the raw action (dense)");
    v("init_randomness", init_randomness, "U(+-r) reset noise");
    v("hold_duration", hold_duration, "held steps per pick");
    v("box_time_limit", box_time_limit, "env steps per box before the episode ends");
    v("max_success", max_success, "picks that end the episode");
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
  }
};

env::EnvSpec JacoPickSpec(const TaskOptions& options);
std::unique_ptr<env::Env> MakeJacoPick(const TaskOptions& options);
env::EnvSpec JacoKeepPickSpec(const TaskOptions& options);
std::unique_ptr<env::ComplexEnv> MakeJacoKeepPick(const TaskOptions& options);

}  // namespace sb::tasks
