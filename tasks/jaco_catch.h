#pragma once
// JacoCatch-v1 (tasks.md 7.2) and JacoKeepCatch-v1 (7.6, "jaco-repetitive-catch"): catch the
// cube thrown from (0, 2, 1.5) by a 110 N push toward the arm, and hold it.
#include <memory>

#include "env/env.h"
#include "tasks/task.h"

namespace sb::tasks {

struct JacoCatchConfig {
  double catch_reward = 100.0;    // per step with the box in the hand and in the air
  double hold_reward = 4.0;       // weight of (1 - |hold target - box|) on those steps
  double ctrl_reward = 1e-4;      // weight of -|a|^2
  double init_randomness = 0.01;  // U(+-r) reset noise
  int random_steps = 10;          // random-action steps before the throw
  int hold_duration = 50;         // held steps for success
  int max_episode_steps = 200;
  // A curriculum over the reset distribution (not the reference's; 0 = off), as jaco-pick's:
  // this share of resets then runs the scripted catch (tasks/jaco_scripted_catch.h) for
  // U{min..max} env steps after the throw, and the episode starts there with its hold count
  // afresh (docs/tasks_jaco.md, "Demonstration starts"). The box is met about 44 steps after
  // the throw, so starts from ~45 steps on begin with the box in the hand.
  double demo_start_prob = 0.0;
  int demo_start_min_steps = 0;
  int demo_start_max_steps = 80;
  // Also not the reference's (0 = off): this share of resets throws the box at once from rest,
  // without the random pre-steps, as jaco-repetitive-catch throws every box (tasks.md 7.6). Such
  // a box has not fallen for 0.08 s before the throw, so it flies about 0.2 m higher.
  double still_throw_prob = 0.0;

  template <class V>
  void Visit(V& v) {
    v("catch_reward", catch_reward, "per step in hand and in the air");
    v("hold_reward", hold_reward, "weight of (1 - |(0.5, 0.2, 0.2) - box|) while held");
    v("ctrl_reward", ctrl_reward, "weight of -|a|^2 on the raw action");
    v("init_randomness", init_randomness, "U(+-r) reset noise");
    v("random_steps", random_steps, "random-action steps before the throw");
    v("hold_duration", hold_duration, "held steps for success");
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
    v("demo_start_prob", demo_start_prob,
      "curriculum: share of resets that start along the scripted catch (0: the reference's)");
    v("demo_start_min_steps", demo_start_min_steps,
      "curriculum: fewest scripted-catch steps before such a start");
    v("demo_start_max_steps", demo_start_max_steps,
      "curriculum: most scripted-catch steps before such a start, U{min..max}");
    v("still_throw_prob", still_throw_prob,
      "curriculum: share of resets thrown from rest without the pre-steps, as "
      "jaco-repetitive-catch throws (0: the reference's)");
  }
};

struct JacoKeepCatchConfig {
  double catch_reward = 100.0;
  double hold_reward = 4.0;
  double ctrl_reward = 1e-4;
  double init_randomness = 0.005;
  int hold_duration = 50;  // held steps per catch
  int wait = 50;           // steps the next box hangs at (0, 2, 1.5) before its throw
  int max_success = 5;
  int max_episode_steps = 1000;

  template <class V>
  void Visit(V& v) {
    v("catch_reward", catch_reward, "per step in hand and in the air (dense)");
    v("hold_reward", hold_reward, "weight of (1 - |(0, 0.2, 0.2) - box|) while held (dense)");
    v("ctrl_reward", ctrl_reward, "weight of -|a|^2 on the raw action (dense)");
    v("init_randomness", init_randomness, "U(+-r) reset noise");
    v("hold_duration", hold_duration, "held steps per catch");
    v("wait", wait, "steps the next box waits before its throw");
    v("max_success", max_success, "catches that end the episode");
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
  }
};

env::EnvSpec JacoCatchSpec(const TaskOptions& options);
std::unique_ptr<env::Env> MakeJacoCatch(const TaskOptions& options);
env::EnvSpec JacoKeepCatchSpec(const TaskOptions& options);
std::unique_ptr<env::ComplexEnv> MakeJacoKeepCatch(const TaskOptions& options);

}  // namespace sb::tasks
