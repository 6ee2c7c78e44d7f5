#pragma once
// Walker2dJump-v1 (tasks.md 4.4): run and jump over one 0.4 m curb placed 5.5-8.5 m ahead.
#include "tasks/task_factory.h"
#include "tasks/walker_config.h"

namespace sb::tasks {

struct WalkerJumpConfig : WalkerPrimitiveConfig, WalkerCurbFields {
  double success_reward = 100.0;  // on reaching x_agent > success_x
  double curb_x = 7.0;            // m, nominal curb centre
  double curb_randomness = 1.5;   // m, curb centre U(+-)
  double curb_detect_dist = 5.0;  // m, curb observed when its front is this close
  double success_x = 15.0;        // m, x_agent beyond which the episode succeeds
  // curriculum (not the reference's; off by default): a share of resets put the curb in one of
  // up to three bands, drawn evenly, where the policy fails most (docs/learning_results.md)
  double curb_focus_prob = 0.0;  // share of resets with the curb in a focus band
  double curb_focus_x1 = 0.0;    // m, band centres; 0 = no band
  double curb_focus_x2 = 0.0;
  double curb_focus_x3 = 0.0;
  double curb_focus_width = 0.25;  // m, U(+-) about a band's centre

  template <class V>
  void Visit(V& v) {
    VisitRunning(v);
    VisitLeapRewards(v, "once for passing; k/3 of it per foot crossing");
    v("success_reward", success_reward, "on reaching success_x");
    v("collision_penalty", collision_penalty, "on a curb contact");
    VisitCtrl(v);
    VisitSpeedClips(v);
    v("success_dist_after_curb", success_dist_after_curb, "m past the back face to pass");
    v("curb_x", curb_x, "m, nominal curb centre");
    v("curb_randomness", curb_randomness, "m, U(+-) on the curb centre");
    v("curb_height", curb_height, "m, curb half height");
    v("curb_detect_dist", curb_detect_dist, "m, detection range of the curb observation");
    v("success_x", success_x, "m, success when x_agent exceeds it");
    v("done_when_collide", done_when_collide, "a curb contact terminates");
    v("curb_focus_prob", curb_focus_prob, "curriculum: share of resets with the curb in a band");
    v("curb_focus_x1", curb_focus_x1, "curriculum: m, first band's centre (0 = none)");
    v("curb_focus_x2", curb_focus_x2, "curriculum: m, second band's centre (0 = none)");
    v("curb_focus_x3", curb_focus_x3, "curriculum: m, third band's centre (0 = none)");
    v("curb_focus_width", curb_focus_width, "curriculum: m, U(+-) about a band's centre");
    VisitPushesAndReset(v);
  }
};

extern const PrimitiveFactory kWalkerJumpTask;

}  // namespace sb::tasks
