#pragma once
// Walker2dCrawl-v1 (tasks.md 4.5): move forward under a 12 m ceiling whose underside is at 0.9 m.
#include "tasks/task_factory.h"
#include "tasks/walker_config.h"

namespace sb::tasks {

struct WalkerCrawlConfig : WalkerPrimitiveConfig {
  double collision_penalty = 10.0;  // on a ceiling contact
  double x_vel_limit = 3.0;         // m/s, peak of vclip
  double ceil_height = 1.0;         // m, ceiling centre height (underside 0.9 m)
  double ceil_start = 2.0;          // m, x where the ceiling begins (it is 12 m long)
  bool done_when_collide = true;    // a ceiling contact terminates

  WalkerCrawlConfig() {
    apply_force = 300.0;
    min_height = 0.3;
  }

  template <class V>
  void Visit(V& v) {
    VisitRunning(v);
    v("collision_penalty", collision_penalty, "on a ceiling contact");
    VisitCtrl(v);
    v("x_vel_limit", x_vel_limit, "m/s, peak of vclip");
    v("ceil_height", ceil_height, "m, ceiling centre height");
    v("ceil_start", ceil_start, "m, x where the ceiling begins");
    v("done_when_collide", done_when_collide, "a ceiling contact terminates");
    VisitPushesAndReset(v);
  }
};

extern const PrimitiveFactory kWalkerCrawlTask;

}  // namespace sb::tasks
