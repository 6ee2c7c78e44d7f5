#pragma once
// Walker2dPatrol-v1 (tasks.md 4.6): run back and forth between goal lines at +-2 m, balancing
// after each turn; a complex task over walker-forward, walker-backward, walker-balance.
#include "tasks/task_factory.h"
#include "tasks/walker_config.h"

namespace sb::tasks {

struct WalkerPatrolConfig : WalkerConfigBase {
  double height_reward = 2.0;        // weight of -|1.1 - delta_h| (per m)
  double success_reward = 100.0;     // dense reward for each turn
  double x_vel_limit = 3.0;          // m/s, peak of vclip
  double min_turn_vclip = 2.0;       // m/s: a turn with vclip(u) below this ends the episode
  double track_length = 2.0;         // m, goal lines at +-track_length
  bool with_balance = true;          // the meta-policy inserts balance after each turn
  bool random_direction = true;      // first direction drawn at reset
  bool forward_first = true;         // first direction when not random
  int max_success = 5;               // turns that end the episode
  int one_way_time_limit = 800;      // steps allowed per leg
  int balance_success_length = 100;  // steps above balance_min_height that complete balance
  double balance_min_height = 0.8;   // m

  WalkerPatrolConfig() {
    NoPushes();
    max_episode_steps = 10000;
  }

  template <class V>
  void Visit(V& v) {
    VisitRunning(v, "weight of vclip(direction * v), per m/s");
    v("height_reward", height_reward, "weight of -|1.1 - delta_h|, per m");
    v("success_reward", success_reward, "dense reward per turn");
    VisitCtrl(v);
    v("x_vel_limit", x_vel_limit, "m/s, peak of vclip");
    v("min_turn_vclip", min_turn_vclip, "m/s, a turn with vclip(u) below it fails");
    v("track_length", track_length, "m, goal lines at +-track_length");
    v("with_balance", with_balance, "balance after each turn");
    v("random_direction", random_direction, "first direction drawn at reset");
    v("forward_first", forward_first, "first direction when not random");
    v("max_success", max_success, "turns that end the episode");
    v("one_way_time_limit", one_way_time_limit, "steps allowed per leg");
    v("balance_success_length", balance_success_length, "steps that complete balance");
    v("balance_min_height", balance_min_height, "m, height balance must keep");
    VisitPushes(v);
    VisitReset(v);
  }
};

// Primitive indices into spec().primitives.
enum PatrolPrimitive { kPatrolForward = 0, kPatrolBackward = 1, kPatrolBalance = 2 };

// The meta-policy rule (get_next_primitive): balance right after a turn (clearing the flag),
// otherwise forward for direction +1 and backward for -1.
int PatrolNextPrimitive(double direction, bool with_balance, bool* balance_period);

extern const ComplexFactory kWalkerPatrolTask;

}  // namespace sb::tasks
