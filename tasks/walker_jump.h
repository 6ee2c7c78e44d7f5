#pragma once
// Walker2dJump-v1 (tasks.md 4.4): run and jump over one 0.4 m curb placed 5.5-8.5 m ahead.
#include <memory>

#include "env/env.h"
#include "tasks/task.h"
#include "tasks/walker_config.h"

namespace sb::tasks {

struct WalkerJumpConfig : WalkerConfigBase {
  double height_reward = 2.0;       // weight of -|1.1 - delta_h| (per m)
  double jump_reward = 100.0;       // per m/s of clipped vertical torso speed at a torso crossing
  double pass_reward = 200.0;       // once for passing the curb; k/3 of it per foot crossing
  double success_reward = 100.0;    // on reaching x_agent > success_x
  double collision_penalty = 10.0;  // on a curb contact
  double x_vel_limit = 3.0;         // m/s, peak of vclip
  double y_vel_limit = 2.0;         // m/s, clip of the vertical torso speed
  double success_dist_after_curb = 1.5;  // m past the curb's back face for the pass stage
  double curb_x = 7.0;                   // m, nominal curb centre
  double curb_randomness = 1.5;          // m, curb centre U(+-)
  double curb_height = 0.2;              // m, half height of the curb (0.4 m tall)
  double curb_detect_dist = 5.0;         // m, curb observed when its front is this close
  double success_x = 15.0;               // m, x_agent beyond which the episode succeeds
  bool done_when_collide = true;         // a curb contact terminates
  int random_steps = 5;                  // random-action steps at reset

  template <class V>
  void Visit(V& v) {
    VisitRunning(v);
    v("height_reward", height_reward, "weight of -|1.1 - delta_h|, per m");
    v("jump_reward", jump_reward, "per m/s of vertical torso speed at each torso crossing");
    v("pass_reward", pass_reward, "once for passing; k/3 of it per foot crossing");
    v("success_reward", success_reward, "on reaching success_x");
    v("collision_penalty", collision_penalty, "on a curb contact");
    VisitCtrl(v);
    v("x_vel_limit", x_vel_limit, "m/s, peak of vclip");
    v("y_vel_limit", y_vel_limit, "m/s, clip of the vertical torso speed");
    v("success_dist_after_curb", success_dist_after_curb, "m past the back face to pass");
    v("curb_x", curb_x, "m, nominal curb centre");
    v("curb_randomness", curb_randomness, "m, U(+-) on the curb centre");
    v("curb_height", curb_height, "m, curb half height");
    v("curb_detect_dist", curb_detect_dist, "m, detection range of the curb observation");
    v("success_x", success_x, "m, success when x_agent exceeds it");
    v("done_when_collide", done_when_collide, "a curb contact terminates");
    VisitPushes(v);
    v("random_steps", random_steps, "random-action steps at reset");
    VisitReset(v);
  }
};

env::EnvSpec WalkerJumpSpec(const TaskOptions& options);
std::unique_ptr<env::Env> MakeWalkerJump(const TaskOptions& options);

}  // namespace sb::tasks
