#pragma once
// JacoServe-v1 (tasks.md 7.7, "jaco-serve"): toss the ball from the table to an apex of 2 m,
// then hit it as it falls back through 1 m toward the target on the wall; a complex task over
// jaco-toss and jaco-hit.
#include <memory>

#include "env/env.h"
#include "tasks/task.h"

namespace sb::tasks {

struct JacoServeConfig {
  double guide_reward = 100.0;         // per m of hand approach to the ball's initial top
  double pick_reward = 200.0;          // per m of new ball height in hand, up to 0.7 m
  double release_reward = 50.0;        // once, the ball above 0.7 m out of the hand
  double up_reward = 50.0;             // at the apex: 50 (1 - |2 - z| / 2), +50 within 0.1 m
  double pos_stable_reward = 2.0;      // weight of -(|x - 0.4| + |y - 0.3| - 0.5) until the hit
  double success_toss_reward = 100.0;  // the falling ball within 0.1 m of (0.4, 0.3) in x, y
  double x_vel_reward = 1.0;           // weight of -|ball x speed| after the hit
  double hit_reward = 100.0;           // at the touch: 100 (1 - |z - 1|), +100 within 0.1 m
  double target_reward = 200.0;        // on reaching the target (partial credit on landing)
  double success_reward = 1000.0;      // on reaching the target
  double ctrl_reward = 1e-4;           // weight of -|a|^2 on the raw action
  double release_height = 0.7;         // m
  double max_height = 2.0;             // m, apex target
  double hit_height = 1.0;             // m
  double target_height = 1.2;          // m, target centre z
  double hit_threshold = 0.1;          // m, |z - hit_height| of a good hit
  double target_threshold = 0.2;       // m, the env's success radius around the target
  double random_box = 0.04;            // m, U(+-) on the ball's start x and y
  double init_randomness = 0.005;      // U(+-r) reset noise on qpos and qvel
  int max_episode_steps = 300;

  template <class V>
  void Visit(V& v) {
    v("guide_reward", guide_reward, "per m of approach to the ball's initial top (dense)");
    v("pick_reward", pick_reward, "per m of new ball height in hand, up to release_height (dense)");
    v("release_reward", release_reward, "once, ball above release_height out of the hand (dense)");
    v("up_reward", up_reward, "apex term, doubled within 0.1 m of max_height (dense)");
    v("pos_stable_reward", pos_stable_reward,
      "weight of -(L1 distance to (0.4, 0.3) - 0.5) until the hit (dense)");
    v("success_toss_reward", success_toss_reward, "falling ball over the start (dense)");
    v("x_vel_reward", x_vel_reward, "weight of -|ball x speed| after the hit (dense)");
    v("hit_reward", hit_reward, "touch term, doubled within hit_threshold (dense)");
    v("target_reward", target_reward, "on reaching the target (dense)");
    v("success_reward", success_reward, "on reaching the target (dense)");
    v("ctrl_reward", ctrl_reward, "weight of -|a|^2 on the raw action (dense)");
    v("release_height", release_height, "m; also the toss primitive's completion height");
    v("max_height", max_height, "m, apex target");
    v("hit_height", hit_height, "m");
    v("target_height", target_height, "m, target centre z");
    v("hit_threshold", hit_threshold, "m");
    v("target_threshold", target_threshold, "m");
    v("random_box", random_box, "m, U(+-) on the ball's start x, y");
    v("init_randomness", init_randomness, "U(+-r) reset noise");
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
  }
};

enum ServePrimitive { kServeToss = 0, kServeHit = 1 };

// The meta-policy rule (tasks.md 7.7): hit once the ball has been released, else toss.
inline int ServeNextPrimitive(bool released) { return released ? kServeHit : kServeToss; }

env::EnvSpec JacoServeSpec(const TaskOptions& options);
std::unique_ptr<env::ComplexEnv> MakeJacoServe(const TaskOptions& options);

}  // namespace sb::tasks
