#include "tasks/jaco_pick_logic.h"

#include <algorithm>

namespace sb::tasks {

PickStep PickTracker::Step(const JacoWorld& world, const PickRewardConfig& c) {
  PickStep s;
  ++t_;
  config_hold_z_ = c.hold_height;
  const Eigen::Vector3d box = world.ObjectPos();
  const double dist_hand = (box - world.HandPos()).norm();
  s.in_hand = dist_hand < kInHandDistance;
  s.in_air = box.z() > 0.05;
  if (s.in_hand && s.in_air) {
    picked_ = true;
    const double h = std::min(c.pick_height_cap, box.z());
    if (pick_height_ < h) {
      s.pick = c.pick_reward * (h - pick_height_);
      pick_height_ = box.z();
    }
    s.hold = c.hold_reward * (1.0 - (hold_target() - box).norm());
    ++hold_;
    if (hold_ == c.hold_duration) {
      s.success = true;
      s.success_bonus = c.success_reward * (c.box_time_limit - t_);
    }
  }
  if (!picked_) {
    s.guide = c.guide_reward * (prev_dist_ - dist_hand);
    prev_dist_ = dist_hand;
  }
  s.dropped = picked_ && !s.in_hand;
  return s;
}

}  // namespace sb::tasks
