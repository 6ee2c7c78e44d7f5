#pragma once
// JacoToss-v1 (tasks.md 7.3) and JacoHit-v1 (7.4): toss the ball from the table to an apex of
// 2 m so that it falls back over its start; hit a ball dropped from overhead at 1 m height
// toward the target on the wall.
#include <memory>

#include "env/env.h"
#include "tasks/task.h"

namespace sb::tasks {

struct JacoTossConfig {
  double guide_reward = 100.0;     // per m of hand approach to the ball's initial top
  double pick_reward = 200.0;      // per m of new ball height in hand, up to 0.7 m
  double release_reward = 50.0;    // once, the ball above 0.7 m out of the hand
  double up_reward = 50.0;         // at the apex: 50 (1 - |2 - z| / 2), +50 within 0.1 m
  double pos_stable_reward = 2.0;  // weight of -(|x - 0.4| + |y - 0.3| - 0.5) once picked
  double success_reward = 100.0;   // the ball falls below 0.7 m within 0.1 m of (0.4, 0.3)
  double ctrl_reward = 1e-4;
  double release_height = 0.7;  // m
  double max_height = 2.0;      // m, apex target
  double random_box = 0.04;     // m, U(+-) on the ball's start x and y
  double init_randomness = 0.005;
  int max_episode_steps = 200;
  // A curriculum over the reset distribution (not the reference's; 0 = off), as jaco-catch's:
  // this share of resets then runs the scripted toss (tasks/jaco_scripted_toss.h) for
  // U{min..max} env steps, and the episode starts there (docs/tasks_jaco.md).
  double demo_start_prob = 0.0;
  int demo_start_min_steps = 0;
  int demo_start_max_steps = 100;

  template <class V>
  void Visit(V& v) {
    v("guide_reward", guide_reward, "per m of approach to the ball's initial top");
    v("pick_reward", pick_reward, "per m of new ball height in hand, up to release_height");
    v("release_reward", release_reward, "once, ball above release_height out of the hand");
    v("up_reward", up_reward, "apex term, doubled within 0.1 m of max_height");
    v("pos_stable_reward", pos_stable_reward, "weight of -(L1 distance to (0.4, 0.3) - 0.5)");
    v("success_reward", success_reward, "ball back below release_height over the start");
    v("ctrl_reward", ctrl_reward, "weight of -|a|^2 on the raw action");
    v("release_height", release_height, "m");
    v("max_height", max_height, "m, apex target");
    v("random_box", random_box, "m, U(+-) on the ball's start x, y");
    v("init_randomness", init_randomness, "U(+-r) reset noise");
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
    v("demo_start_prob", demo_start_prob,
      "curriculum: share of resets that start along the scripted toss (0: the reference's)");
    v("demo_start_min_steps", demo_start_min_steps,
      "curriculum: fewest scripted-toss steps before such a start");
    v("demo_start_max_steps", demo_start_max_steps,
      "curriculum: most scripted-toss steps before such a start, U{min..max}");
  }
};

struct JacoHitConfig {
  double x_vel_reward = 1.0;     // weight of -|ball x speed| after the hit
  double hit_reward = 100.0;     // at the touch: 100 (1 - |z - 1|), +100 within 0.1 m of 1 m
  double target_reward = 200.0;  // on reaching the target (partial credit on landing)
  double success_reward = 1000.0;
  double ctrl_reward = 1e-4;
  double hit_height = 1.0;        // m
  double target_height = 1.2;     // m, target centre z
  double hit_threshold = 0.1;     // m
  double target_threshold = 0.2;  // m
  double random_box = 0.1;        // m, U(+-) on the ball's start position and velocity
  double init_randomness = 0.005;
  int random_steps = 10;
  int max_episode_steps = 200;
  // The curriculum of JacoTossConfig, with the scripted hit (tasks/jaco_scripted_hit.h), run
  // after the reference's reset including its random steps.
  double demo_start_prob = 0.0;
  int demo_start_min_steps = 0;
  int demo_start_max_steps = 60;

  template <class V>
  void Visit(V& v) {
    v("x_vel_reward", x_vel_reward, "weight of -|ball x speed| after the hit");
    v("hit_reward", hit_reward, "touch term, doubled within hit_threshold of hit_height");
    v("target_reward", target_reward, "on reaching the target");
    v("success_reward", success_reward, "on reaching the target");
    v("ctrl_reward", ctrl_reward, "weight of -|a|^2 on the raw action");
    v("hit_height", hit_height, "m");
    v("target_height", target_height, "m, target centre z");
    v("hit_threshold", hit_threshold, "m");
    v("target_threshold", target_threshold, "m");
    v("random_box", random_box, "m, U(+-) on the ball's start position and velocity");
    v("init_randomness", init_randomness, "U(+-r) reset noise");
    v("random_steps", random_steps, "random-action steps at reset");
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
    v("demo_start_prob", demo_start_prob,
      "curriculum: share of resets that start along the scripted hit (0: the reference's)");
    v("demo_start_min_steps", demo_start_min_steps,
      "curriculum: fewest scripted-hit steps before such a start");
    v("demo_start_max_steps", demo_start_max_steps,
      "curriculum: most scripted-hit steps before such a start, U{min..max}");
  }
};

env::EnvSpec JacoTossSpec(const TaskOptions& options);
std::unique_ptr<env::Env> MakeJacoToss(const TaskOptions& options);
env::EnvSpec JacoHitSpec(const TaskOptions& options);
std::unique_ptr<env::Env> MakeJacoHit(const TaskOptions& options);

}  // namespace sb::tasks
