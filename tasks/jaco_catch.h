#pragma once
// JacoCatch-v1 (tasks.md 7.2) and JacoKeepCatch-v1 (7.6, "jaco-repetitive-catch"): catch the
// cube thrown from (0, 2, 1.5) by a 110 N push toward the arm, and hold it.
#include "tasks/jaco_config.h"
#include "tasks/task_factory.h"

namespace sb::tasks {

struct JacoCatchConfig : JacoConfigBase, DemoStartConfig, JacoCatchRewards {
  int random_steps = 10;  // random-action steps before the throw
  // Not the reference's (0 = off): this share of resets throws the box at once from rest,
  // without the random pre-steps, as jaco-repetitive-catch throws every box (tasks.md 7.6). Such
  // a box has not fallen for 0.08 s before the throw, so it flies about 0.2 m higher.
  double still_throw_prob = 0.0;
  // Not the reference's (0 = off): a still throw first hangs the box at (0, 2, 1.5) for
  // U{0..still_wait_max} env steps while the policy acts, as jaco-repetitive-catch's later boxes
  // hang for 49 steps before their throw (tasks.md 7.6).
  int still_wait_max = 0;

  // The demonstration is the scripted catch (tasks/jaco_scripted_catch.h), after the throw. The
  // box is met about 44 steps after the throw, so starts from ~45 steps on begin with the box in
  // the hand (the hold count afresh).
  JacoCatchConfig() {
    init_randomness = 0.01;
    demo_start_max_steps = 80;
  }

  template <class V>
  void Visit(V& v) {
    VisitCatchRewards(v, false, "weight of (1 - |(0.5, 0.2, 0.2) - box|) while held");
    VisitCtrl(v);
    VisitInitRandomness(v);
    v("random_steps", random_steps, "random-action steps before the throw");
    v("hold_duration", hold_duration, "held steps for success");
    VisitLimit(v);
    VisitDemoStart(v, "catch");
    v("still_throw_prob", still_throw_prob,
      "curriculum: share of resets thrown from rest without the pre-steps, as "
      "jaco-repetitive-catch throws (0: the reference's)");
    v("still_wait_max", still_wait_max,
      "curriculum: a still throw's box first hangs U{0..N} steps, as jaco-repetitive-catch's "
      "next boxes hang 49 (0: thrown at once)");
  }
};

struct JacoKeepCatchConfig : JacoConfigBase, JacoCatchRewards {
  int wait = 50;  // steps the next box hangs at (0, 2, 1.5) before its throw
  int max_success = 5;

  JacoKeepCatchConfig() { max_episode_steps = 1000; }

  template <class V>
  void Visit(V& v) {
    VisitCatchRewards(v, true, "weight of (1 - |(0, 0.2, 0.2) - box|) while held");
    VisitCtrl(v, true);
    VisitInitRandomness(v);
    v("hold_duration", hold_duration, "held steps per catch");
    v("wait", wait, "steps the next box waits before its throw");
    v("max_success", max_success, "catches that end the episode");
    VisitLimit(v);
  }
};

extern const PrimitiveFactory kJacoCatchTask;
extern const ComplexFactory kJacoKeepCatchTask;

}  // namespace sb::tasks
