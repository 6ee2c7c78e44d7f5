#pragma once
// The picking bookkeeping of JacoPick (tasks.md 7.1) and JacoKeepPick (7.5): the box reset on
// the table and the per-step pick / hold / guide / success terms.
#include <Eigen/Core>

#include "tasks/jaco_config.h"
#include "tasks/jaco_world.h"

namespace sb::tasks {

// The task config's terms (success_reward: times (box_time_limit - t) at success), and the rest of
// the pick's rule.
struct PickRewardConfig : JacoPickRewards {
  int box_time_limit = 200;      // env steps; the success bonus counts down from it
  double pick_height_cap = 0.3;  // m
  double hold_height = 0.3;      // m, z of the hold target above the start
};

// Events and terms of one pick step.
struct PickStep {
  double pick = 0.0, hold = 0.0, guide = 0.0, success_bonus = 0.0;
  bool success = false;  // hold reached hold_duration this step
  bool dropped = false;  // picked before, not in hand now
  bool in_hand = false, in_air = false;
};

class PickTracker {
 public:
  // Places the box (tasks.md 7.1 reset_box): position (0.5 + U(0, 0.1), 0.2 + U(0, 0.1), 0.03),
  // quaternion (1, 0, 0, 0) + U(+-noise)^4, velocity U(+-noise)^6; arm untouched. `uniform`
  // draws U(lo, hi). Resets the counters and the guide reference.
  template <class Uniform>
  void ResetBox(JacoWorld* world, double noise, Uniform&& uniform) {
    Eigen::VectorXd q = world->qpos(), v = world->qvel();
    q[9] = 0.5 + uniform(0.0, 0.1);
    q[10] = 0.2 + uniform(0.0, 0.1);
    q[11] = kCubeHalfSize;
    q.segment<4>(12) << 1.0, 0.0, 0.0, 0.0;
    for (int i = 12; i < 16; ++i) q[i] += uniform(-noise, noise);
    for (int i = 9; i < 15; ++i) v[i] = uniform(-noise, noise);
    world->SetState(q, v);
    box0_ = q.segment<3>(9);
    t_ = 0;
    hold_ = 0;
    pick_height_ = 0.0;
    picked_ = false;
    prev_dist_ = (world->HandPos() - box0_).norm();
  }
  // Starts the episode's bookkeeping afresh from the world as it is (a curriculum start part-way
  // along a demonstration): counters to zero, not picked, the guide measured from the current
  // hand-box distance. The hold target keeps the box's reset position.
  void RestartCounters(const JacoWorld& world) {
    t_ = 0;
    hold_ = 0;
    pick_height_ = 0.0;
    picked_ = false;
    prev_dist_ = (world.ObjectPos() - world.HandPos()).norm();
  }
  // One step after the simulation: the reference's step order (7.1 steps 1-5).
  PickStep Step(const JacoWorld& world, const PickRewardConfig& c);

  int t() const { return t_; }
  int hold() const { return hold_; }
  bool picked() const { return picked_; }
  Eigen::Vector3d hold_target() const {
    return Eigen::Vector3d(box0_.x(), box0_.y(), config_hold_z_);
  }
  const Eigen::Vector3d& box0() const { return box0_; }

 private:
  Eigen::Vector3d box0_ = Eigen::Vector3d::Zero();
  double config_hold_z_ = 0.3;
  int t_ = 0, hold_ = 0;
  double pick_height_ = 0.0;
  bool picked_ = false;
  double prev_dist_ = 0.0;
};

}  // namespace sb::tasks
