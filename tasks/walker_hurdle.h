#pragma once
// Walker2dHurdle-v1 (tasks.md 4.7): five 0.4 m curbs about 10 m apart; a complex task over
// walker-forward and walker-jump.
#include "tasks/task_factory.h"
#include "tasks/walker_config.h"

namespace sb::tasks {

// The obstacles are five curbs (WalkerObstacleLineConfig has the rewards, the pass rule and the
// curb height).
struct WalkerHurdleConfig : WalkerObstacleLineConfig {
  double first_curb_x = 8.0;      // m, nominal centre of curb 1
  double curb_spacing = 10.0;     // m between nominal centres (8, 18, 28, 38, 48)
  double curb_randomness = 0.5;   // m, U(+-) on each centre
  double curb_detect_dist = 4.0;  // m, detection range of the curb observation

  template <class V>
  void Visit(V& v) {
    VisitLineRewards(v, "per curb passed; k/3 of it per foot crossing", "on a curb contact");
    v("first_curb_x", first_curb_x, "m, nominal centre of curb 1");
    v("curb_spacing", curb_spacing, "m between nominal curb centres");
    v("curb_randomness", curb_randomness, "m, U(+-) on each curb centre");
    v("curb_height", curb_height, "m, curb half height");
    v("curb_detect_dist", curb_detect_dist, "m, detection range of the curb observation");
    v("success_dist_after_curb", success_dist_after_curb, "m past the back face to pass");
    v("min_interval_speed", min_interval_speed, "m/s, mean speed between passes (0 disables)");
    VisitLineEnd(v, "a curb contact terminates", "curbs that end the episode");
  }
};

enum HurdlePrimitive { kHurdleForward = 0, kHurdleJump = 1 };

// The meta-policy rule: forward whenever the curb stage changed since the last call (the first
// call of an episode, with *last_stage = -1, counts as a change), otherwise jump.
int HurdleNextPrimitive(int stage, int* last_stage);

extern const ComplexFactory kWalkerHurdleTask;

}  // namespace sb::tasks
