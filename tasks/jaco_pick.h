#pragma once
// JacoPick-v1 (tasks.md 7.1) and JacoKeepPick-v1 (7.5, "jaco-repetitive-pick"): pick the cube
// off the table and hold it; the complex task picks five cubes that reappear after each pick.
#include "tasks/jaco_config.h"
#include "tasks/task_factory.h"

namespace sb::tasks {

struct JacoPickConfig : JacoConfigBase, DemoStartConfig, JacoPickRewards {
  int random_steps = 10;  // random-action steps at reset
  // A training curriculum (0 = the reference): this share of resets is redrawn until the
  // random-action steps have moved or turned the box, as they do in about 5 % of resets here
  // and in MuJoCo on jaco_pick.xml (docs/tasks_jaco.md), and where a skill fails most.
  double disturbed_start_prob = 0.0;

  // The demonstration is the scripted pick (tasks/jaco_scripted_pick.h); raising min first and
  // lowering it stage by stage is a reverse curriculum.
  JacoPickConfig() {
    init_randomness = 0.01;  // also on the box quaternion and velocity
    demo_start_max_steps = 200;
  }

  template <class V>
  void Visit(V& v) {
    VisitPickRewards(v, false);
    VisitCtrl(v);
    VisitInitRandomness(v);
    v("random_steps", random_steps, "random-action steps at reset");
    v("disturbed_start_prob", disturbed_start_prob,
      "training: share of resets redrawn until the random steps have moved or turned the box");
    v("hold_duration", hold_duration, "held steps for success");
    VisitLimit(v);
    VisitDemoStart(v, "pick");
  }
};

struct JacoKeepPickConfig : JacoConfigBase, JacoPickRewards {
  int box_time_limit = 200;  // env steps per box before the episode ends
  int max_success = 5;       // picks that end the episode

  JacoKeepPickConfig() { max_episode_steps = 1000; }

  template <class V>
  void Visit(V& v) {
    VisitPickRewards(v, true);
    VisitCtrl(v, true);
    VisitInitRandomness(v);
    v("hold_duration", hold_duration, "held steps per pick");
    v("box_time_limit", box_time_limit, "env steps per box before the episode ends");
    v("max_success", max_success, "picks that end the episode");
    VisitLimit(v);
  }
};

extern const PrimitiveFactory kJacoPickTask;
extern const ComplexFactory kJacoKeepPickTask;

}  // namespace sb::tasks
