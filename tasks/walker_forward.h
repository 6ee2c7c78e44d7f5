#pragma once
// Walker2dForward-v1 and Walker2dBackward-v1 (tasks.md 4.1, 4.2): run at 3 m/s, upright.
#include "tasks/task_factory.h"
#include "tasks/walker_config.h"

namespace sb::tasks {

struct WalkerForwardConfig : WalkerPrimitiveConfig {
  double height_reward = 1.0;  // weight of -|1.1 - delta_h| (per m)
  double x_vel_limit = 3.0;    // m/s, peak of vclip

  WalkerForwardConfig() { x_vel_reward = 1.0; }

  template <class V>
  void Visit(V& v) {
    VisitRunning(v);
    v("height_reward", height_reward, "weight of -|1.1 - delta_h|, per m");
    VisitCtrl(v);
    v("x_vel_limit", x_vel_limit, "m/s, peak of vclip");
    VisitPushesAndReset(v);
  }
};
using WalkerBackwardConfig = WalkerForwardConfig;

extern const PrimitiveFactory kWalkerForwardTask;
extern const PrimitiveFactory kWalkerBackwardTask;

}  // namespace sb::tasks
