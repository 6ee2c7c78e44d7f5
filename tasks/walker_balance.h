#pragma once
// Walker2dBalance-v1 (tasks.md 4.3): stand still and upright under strong random pushes.
#include "tasks/task_factory.h"
#include "tasks/walker_config.h"

namespace sb::tasks {

struct WalkerBalanceConfig : WalkerPrimitiveConfig {
  double height_reward = 0.5;  // weight of -|1.1 - delta_h| (per m)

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
    VisitCtrl(v);
    VisitPushesAndReset(v, "probability of a push per step");
  }
};

extern const PrimitiveFactory kWalkerBalanceTask;

}  // namespace sb::tasks
