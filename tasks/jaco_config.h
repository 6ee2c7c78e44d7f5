#pragma once
// The field groups that the Jaco tasks' Configs share (tasks.md 7), each with its fields'
// defaults and descriptions once: the control and reset fields of every task, the
// demonstration-start curriculum of the primitives, and the reward terms that a complex task
// takes over from its primitive (there "(dense)" in the descriptions). A task's Config derives
// from the groups it has and lists them in its Visit where its reference's list has them.
#include <string>

#include "tasks/demo_start.h"

namespace sb::tasks {

// A visitor that appends " (dense)" to each description when `dense` (a complex task's copy of a
// primitive's reward terms) and passes the call on to `v`.
template <class V>
struct DenseDocs {
  V& v;
  bool dense;
  template <class T>
  void operator()(const char* name, T& field, const char* doc) {
    if (!dense) return v(name, field, doc);
    const std::string d = std::string(doc) + " (dense)";
    v(name, field, d.c_str());
  }
};

struct JacoConfigBase {
  double ctrl_reward = 1e-4;       // weight of -|a|^2 on the raw action
  double init_randomness = 0.005;  // U(+-r) on qpos and qvel at reset
  int max_episode_steps = 200;

  template <class V>
  void VisitCtrl(V& v, bool dense = false) {
    DenseDocs<V>{v, dense}("ctrl_reward", ctrl_reward, "weight of -|a|^2 on the raw action");
  }
  template <class V>
  void VisitInitRandomness(V& v) {
    v("init_randomness", init_randomness, "U(+-r) reset noise");
  }
  template <class V>
  void VisitLimit(V& v) {
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
  }
};

// The demonstration-start curriculum over the reset distribution (not the reference's; 0 = off):
// this share of resets runs the task's scripted controller for U{min..max} env steps and starts
// the episode there (docs/tasks_jaco.md, "Demonstration starts"; tasks/demo_start.h).
struct DemoStartConfig {
  double demo_start_prob = 0.0;
  int demo_start_min_steps = 0;
  int demo_start_max_steps = 0;  // each task sets its own

  DemoStartKeys demo_start_keys() const {
    return {demo_start_prob, demo_start_min_steps, demo_start_max_steps};
  }
  // `demo`: the controller's name after "scripted" ("pick" for the scripted pick).
  template <class V>
  void VisitDemoStart(V& v, const std::string& demo) {
    const std::string prob = "curriculum: share of resets that start along the scripted " + demo +
                             " (0: the reference's)";
    const std::string min = "curriculum: fewest scripted-" + demo + " steps before such a start";
    const std::string max =
        "curriculum: most scripted-" + demo + " steps before such a start, U{min..max}";
    v("demo_start_prob", demo_start_prob, prob.c_str());
    v("demo_start_min_steps", demo_start_min_steps, min.c_str());
    v("demo_start_max_steps", demo_start_max_steps, max.c_str());
  }
};

// jaco-pick's terms, also jaco-repetitive-pick's (tasks/jaco_pick_logic.h reads them).
struct JacoPickRewards {
  double pick_reward = 100.0;   // per m of new box height, up to 0.3 m
  double hold_reward = 2.0;     // weight of (1 - |(x0, y0, 0.3) - box|) while held
  double guide_reward = 2.0;    // per m of hand-box approach before the pick
  double success_reward = 1.0;  // times (200 - t) at success
  int hold_duration = 50;       // held steps for success

  // pick, hold, guide, success.
  template <class V>
  void VisitPickRewards(V& v, bool dense) {
    DenseDocs<V> d{v, dense};
    d("pick_reward", pick_reward, "per m of new box height, up to 0.3 m");
    d("hold_reward", hold_reward, "weight of (1 - |target - box|) while held");
    d("guide_reward", guide_reward, "per m of hand-box approach before the pick");
    v("success_reward", success_reward,
      dense ? "times (200 - t) per pick (dense)" : "times (200 - t) at success");
  }
};

// jaco-catch's terms, also jaco-repetitive-catch's.
struct JacoCatchRewards {
  double catch_reward = 100.0;  // per step with the box in the hand and in the air
  double hold_reward = 4.0;     // weight of (1 - |hold target - box|) on those steps
  int hold_duration = 50;       // held steps for success

  // catch, hold (`hold_what`, naming the task's hold target, before the suffix).
  template <class V>
  void VisitCatchRewards(V& v, bool dense, const char* hold_what) {
    DenseDocs<V> d{v, dense};
    d("catch_reward", catch_reward, "per step in hand and in the air");
    d("hold_reward", hold_reward, hold_what);
  }
};

// jaco-toss's toss terms, also jaco-serve's toss phase (tasks/jaco_toss_phase.h reads them).
struct JacoTossRewards {
  double guide_reward = 100.0;     // per m of hand approach to the ball's initial top
  double pick_reward = 200.0;      // per m of new ball height in hand, up to 0.7 m
  double release_reward = 50.0;    // once, the ball above 0.7 m out of the hand
  double up_reward = 50.0;         // at the apex: 50 (1 - |2 - z| / 2), +50 within 0.1 m
  double pos_stable_reward = 2.0;  // weight of -(|x - 0.4| + |y - 0.3| - 0.5) once picked
  double release_height = 0.7;     // m
  double max_height = 2.0;         // m, apex target

  // guide, pick, release, up, pos_stable (`pos_stable_what` before the suffix).
  template <class V>
  void VisitTossRewards(V& v, bool dense, const char* pos_stable_what) {
    DenseDocs<V> d{v, dense};
    d("guide_reward", guide_reward, "per m of approach to the ball's initial top");
    d("pick_reward", pick_reward, "per m of new ball height in hand, up to release_height");
    d("release_reward", release_reward, "once, ball above release_height out of the hand");
    d("up_reward", up_reward, "apex term, doubled within 0.1 m of max_height");
    d("pos_stable_reward", pos_stable_reward, pos_stable_what);
  }
};

// jaco-hit's terms and geometry, also jaco-serve's hit phase.
struct JacoHitRewards {
  double x_vel_reward = 1.0;       // weight of -|ball x speed| after the hit
  double hit_reward = 100.0;       // at the touch: 100 (1 - |z - 1|), +100 within 0.1 m of 1 m
  double target_reward = 200.0;    // on reaching the target (partial credit on landing)
  double success_reward = 1000.0;  // on reaching the target
  double hit_height = 1.0;         // m
  double target_height = 1.2;      // m, target centre z
  double hit_threshold = 0.1;      // m, |z - hit_height| of a good hit
  double target_threshold = 0.2;   // m, the env's success radius around the target

  // x_vel, hit, target, success (`hit_what` before the suffix).
  template <class V>
  void VisitHitRewards(V& v, bool dense, const char* hit_what) {
    DenseDocs<V> d{v, dense};
    d("x_vel_reward", x_vel_reward, "weight of -|ball x speed| after the hit");
    d("hit_reward", hit_reward, hit_what);
    d("target_reward", target_reward, "on reaching the target");
    d("success_reward", success_reward, "on reaching the target");
  }
  // hit_height, target_height, hit_threshold, target_threshold.
  template <class V>
  void VisitHitGeometry(V& v) {
    v("hit_height", hit_height, "m");
    v("target_height", target_height, "m, target centre z");
    v("hit_threshold", hit_threshold, "m");
    v("target_threshold", target_threshold, "m");
  }
};

}  // namespace sb::tasks
