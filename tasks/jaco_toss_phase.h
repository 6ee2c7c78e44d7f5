#pragma once
// The toss up to its apex, as jaco-toss and jaco-serve's toss phase both run it (tasks.md 7.3,
// 7.7), in the reference's order: the guide term until the pick, the pick term up to the release
// height, the failures (dropped after a pick, carried above the release height), the release,
// then the apex, which must lie within 0.1 m of max_height. Config: JacoTossConfig or
// JacoServeConfig (guide_reward, pick_reward, release_height, release_reward, up_reward,
// max_height). At() places the scenes' markers.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "physics/types.h"

namespace sb::tasks {

// The pose of a marker at p, unrotated (the release and apex markers, the target).
inline physics::Pose At(const Eigen::Vector3d& p) {
  physics::Pose X;
  X.p = p;
  return X;
}

// What the ball is doing after a step's simulation.
struct BallState {
  double z = 0.0;        // m, height of the centre
  bool in_hand = false;  // within 0.10 m of the hand point
  bool in_air = false;   // above the ground by 0.03 m
  double d_top = 0.0;    // m, hand point to the ball's initial top
};

struct TossTerms {
  double guide = 0.0, pick = 0.0, release = 0.0, up = 0.0;
  bool done = false;  // a failure of the toss
};

class TossPhase {
 public:
  // At reset: the ball's top and the hand point's distance to it start the guide term.
  void Reset(const Eigen::Vector3d& ball_top, const Eigen::Vector3d& hand) {
    ball_top_ = ball_top;
    prev_d_ = (hand - ball_top_).norm();
    picked_ = released_ = falling_ = false;
    pick_height_ = max_h_ = 0.0;
  }

  const Eigen::Vector3d& ball_top() const { return ball_top_; }
  bool picked() const { return picked_; }
  bool released() const { return released_; }
  bool falling() const { return falling_; }  // past a good apex

  template <class Config>
  TossTerms Step(const Config& c, const BallState& b) {
    TossTerms t;
    if (!picked_ && !(b.in_hand && b.in_air)) {
      t.guide = c.guide_reward * (prev_d_ - b.d_top);
      prev_d_ = b.d_top;
    }
    if (b.in_hand && !released_ && pick_height_ < std::min(b.z, c.release_height)) {
      t.pick = c.pick_reward * (std::min(b.z, c.release_height) - pick_height_);
      picked_ = true;
      pick_height_ = b.z;
    }
    if (picked_ && !b.in_hand && !b.in_air) t.done = true;  // dropped
    if (!released_ && b.z > c.release_height) {
      if (b.in_hand) {
        t.done = true;  // carried above the release height
      } else {
        t.release = c.release_reward;
        released_ = true;
      }
    }
    if (released_ && !falling_) {
      if (max_h_ < b.z) {
        max_h_ = b.z;
      } else {  // the apex step
        t.up = c.up_reward * (1.0 - std::abs(c.max_height - b.z) / c.max_height);
        if (std::abs(b.z - c.max_height) < 0.1) {
          t.up += c.up_reward;
          falling_ = true;
        } else {
          t.done = true;
        }
      }
    }
    return t;
  }

 private:
  Eigen::Vector3d ball_top_ = Eigen::Vector3d::Zero();  // the ball's initial top, fixed
  double prev_d_ = 0.0, pick_height_ = 0.0, max_h_ = 0.0;
  bool picked_ = false, released_ = false, falling_ = false;
};

}  // namespace sb::tasks
