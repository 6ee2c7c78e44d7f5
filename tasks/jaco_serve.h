#pragma once
// JacoServe-v1 (tasks.md 7.7, "jaco-serve"): toss the ball from the table to an apex of 2 m,
// then hit it as it falls back through 1 m toward the target on the wall; a complex task over
// jaco-toss and jaco-hit.
#include "tasks/jaco_config.h"
#include "tasks/task_factory.h"

namespace sb::tasks {

// The toss phase's terms as jaco-toss's, the hit phase's as jaco-hit's.
struct JacoServeConfig : JacoConfigBase, JacoTossRewards, JacoHitRewards {
  double success_toss_reward = 100.0;  // the falling ball within 0.1 m of (0.4, 0.3) in x, y
  double random_box = 0.04;            // m, U(+-) on the ball's start x and y

  JacoServeConfig() { max_episode_steps = 300; }

  template <class V>
  void Visit(V& v) {
    VisitTossRewards(v, true, "weight of -(L1 distance to (0.4, 0.3) - 0.5) until the hit");
    v("success_toss_reward", success_toss_reward, "falling ball over the start (dense)");
    VisitHitRewards(v, true, "touch term, doubled within hit_threshold");
    VisitCtrl(v, true);
    v("release_height", release_height, "m; also the toss primitive's completion height");
    v("max_height", max_height, "m, apex target");
    VisitHitGeometry(v);
    v("random_box", random_box, "m, U(+-) on the ball's start x, y");
    VisitInitRandomness(v);
    VisitLimit(v);
  }
};

enum ServePrimitive { kServeToss = 0, kServeHit = 1 };

// The meta-policy rule (tasks.md 7.7): hit once the ball has been released, else toss.
inline int ServeNextPrimitive(bool released) { return released ? kServeHit : kServeToss; }

extern const ComplexFactory kJacoServeTask;

}  // namespace sb::tasks
