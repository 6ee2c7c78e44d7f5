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

  template <class V>
  void Visit(V& v) {
    v("catch_reward", catch_reward, "per step in hand and in the air");
    v("hold_reward", hold_reward, "weight of (1 - |(0.5, 0.2, 0.2) - box|) while held");
    v("ctrl_reward", ctrl_reward, "weight of -|a|^2 on the raw action");
    v("init_randomness", init_randomness, "U(+-r) reset noise");
    v("random_steps", random_steps, "random-action steps before the throw");
    v("hold_duration", hold_duration, "held steps for success");
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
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
