#pragma once
// Walker2dBalance-v1 (tasks.md 4.3): stand still and upright under strong random pushes.
#include "tasks/task_factory.h"
#include "tasks/walker_config.h"

namespace sb::tasks {

struct WalkerBalanceConfig : WalkerPrimitiveConfig {
  double height_reward = 0.5;  // weight of -|1.1 - delta_h| (per m)
  // Not the reference's (0: off, and then no draw): after the pre-steps, the root's x velocity
  // gains U(+-start_speed) m/s. Why: inside walker-patrol the transitions hand the walker to
  // balance at 2-4 m/s (docs/learning_results.md, session 19), far from this task's standing
  // starts; a curriculum over the reset distribution, the criterion checked without it.
  double start_speed = 0.0;

  WalkerBalanceConfig() {
    x_vel_reward = 1.0;  // here the weight of -|v|
    foot_reward = 0.0;
    apply_force = 400.0;
    prob_apply_force = 0.1;
    random_steps = 10;
  }

  template <class V>
  void Visit(V& v) {
    VisitRunning(v, "weight of -|v|, per m/s");
    v("height_reward", height_reward, "weight of -|1.1 - delta_h|, per m");
    v("start_speed", start_speed,
      "m/s, bound of a uniform x velocity added after the pre-steps (0: off)");
    VisitCtrl(v);
    VisitPushesAndReset(v, "probability of a push per step");
  }
};

extern const PrimitiveFactory kWalkerBalanceTask;

}  // namespace sb::tasks
