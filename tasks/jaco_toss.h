#pragma once
// JacoToss-v1 (tasks.md 7.3) and JacoHit-v1 (7.4): toss the ball from the table to an apex of
// 2 m so that it falls back over its start; hit a ball dropped from overhead at 1 m height
// toward the target on the wall.
#include "tasks/jaco_config.h"
#include "tasks/task_factory.h"

namespace sb::tasks {

struct JacoTossConfig : JacoConfigBase, DemoStartConfig, JacoTossRewards {
  double success_reward = 100.0;  // the ball falls below 0.7 m within 0.1 m of (0.4, 0.3)
  double random_box = 0.04;       // m, U(+-) on the ball's start x and y

  // The demonstration is the scripted toss (tasks/jaco_scripted_toss.h).
  JacoTossConfig() { demo_start_max_steps = 100; }

  template <class V>
  void Visit(V& v) {
    VisitTossRewards(v, false, "weight of -(L1 distance to (0.4, 0.3) - 0.5)");
    v("success_reward", success_reward, "ball back below release_height over the start");
    VisitCtrl(v);
    v("release_height", release_height, "m");
    v("max_height", max_height, "m, apex target");
    v("random_box", random_box, "m, U(+-) on the ball's start x, y");
    VisitInitRandomness(v);
    VisitLimit(v);
    VisitDemoStart(v, "toss");
  }
};

struct JacoHitConfig : JacoConfigBase, DemoStartConfig, JacoHitRewards {
  double random_box = 0.1;  // m, U(+-) on the ball's start position and velocity
  int random_steps = 10;

  // The demonstration is the scripted hit (tasks/jaco_scripted_hit.h), run after the
  // reference's reset including its random steps.
  JacoHitConfig() { demo_start_max_steps = 60; }

  template <class V>
  void Visit(V& v) {
    VisitHitRewards(v, false, "touch term, doubled within hit_threshold of hit_height");
    VisitCtrl(v);
    VisitHitGeometry(v);
    v("random_box", random_box, "m, U(+-) on the ball's start position and velocity");
    VisitInitRandomness(v);
    v("random_steps", random_steps, "random-action steps at reset");
    VisitLimit(v);
    VisitDemoStart(v, "hit");
  }
};

extern const PrimitiveFactory kJacoTossTask;
extern const PrimitiveFactory kJacoHitTask;

}  // namespace sb::tasks
