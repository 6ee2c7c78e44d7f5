#pragma once
// A scripted hitting controller for jaco-hit (tasks.md 7.4). The ball falls from about 2 m;
// from the first observation the controller predicts its free fall and holds the hand palm up,
// fingers open, below the point where the ball will be at the hit height, so that the ball
// lands in the palm (the ball-robot contact is inelastic: it stops there); it closes the
// fingers on it, winds back in joint space to the start of a straight throw line with the palm
// facing the launch direction, and throws (ThrowMotion, tasks/jaco_scripted_toss.h): the hand
// accelerates until the ball's free flight would reach the aim on the wall, then brakes with
// the fingers open, and the ball flies on. It reads only the 39-d observation of tasks.md 6.
// Used as a demonstration (the curriculum's starts, `skillbridge bc`) and by the tests; not
// part of any reward.
#include <Eigen/Core>

#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted.h"
#include "tasks/jaco_scripted_toss.h"

namespace sb::tasks {

// The hand rotation whose palm faces `normal` (the hand's +z, palm to wrist, is -normal), with
// its closing axis x horizontal, then turned by `roll` about the normal.
physics::Quat PalmFacing(const physics::Vec3& normal, double roll = 0.0);
// Launch speed from p at `elevation` toward `aim` (gravity only); NaN if it cannot get there.
double LaunchSpeed(const physics::Vec3& p, const physics::Vec3& aim, double elevation);
// Whether a ball's free flight from (ball, v) reaches the plane y = aim.y no lower than
// `margin` below the aim (and moves toward it at 1 m/s or more).
bool WillReachAim(const physics::Vec3& ball, const physics::Vec3& v, const physics::Vec3& aim,
                  double margin);

struct ScriptedHitConfig {
  double catch_height = 1.0;     // m, ball centre where it meets the palm
  double palm_offset = 0.08;     // m, hand point below the ball centre at the meeting
  int travel_steps = 30;         // env steps of the joint-space move to the catch pose
  double gain_scale = 2.0;       // of the PD gains
  double grip = 0.5;             // finger control while holding
  double close_distance = 0.06;  // m, ball-hand distance that closes the fingers
  int hold_steps = 2;            // env steps holding the caught ball before the wind-up
  int windup_steps = 25;         // env steps of the move to the throw's start
  int settle_steps = 8;          // env steps at the start before the throw
  // the throw: the ball aimed at `aim` with the launch elevation `elevation`
  double aim_x = 0.4, aim_y = 1.88, aim_z = 1.2;        // m
  double elevation = 0.7;                               // rad above the horizontal
  double start_x = 0.4, start_y = 0.0, start_z = 0.62;  // m, hand point at the throw's start
  double accel = 40.0;                                  // m/s^2 of the commanded hand
  double brake = 60.0;                                  // m/s^2 after the release
  double elevation_bias = 0.2;  // rad, the hand's line above the planned launch
  double azimuth_bias = 0.0;    // rad, the hand's line turned about the vertical
  // m: the hand brakes once the ball's free flight would pass the aim's plane no lower than
  // this below the aim (it gains a little more while the hand slows)
  double release_margin = 0.1;
};

class ScriptedHit : ScriptedJacoController<ScriptedHitConfig, 39> {
 public:
  enum Phase { kCatch, kHold, kWindup, kThrow, kRelease };
  ScriptedHit(const JacoKinematics& kinematics, const ScriptedHitConfig& config = {});

  // Plans the catch from the first observation (39-d: ball position 9..11, velocity 21..23).
  void Reset(const Eigen::VectorXd& obs);
  // The action for this observation (39-d); advances the clock by one env step.
  Eigen::VectorXd Act(const Eigen::VectorXd& obs);
  Phase phase() const { return clock_.phase(); }
  double launch_speed() const { return launch_speed_; }
  // The throw planned at Reset (or at the hold), and the joints at its start.
  const ThrowMotion& throw_motion() const { return throw_; }
  const Eigen::VectorXd& start_joints() const { return q_start_; }

 private:
  PhaseClock<Phase> clock_{kCatch};
  int steps_ = 0;
  bool closed_ = false;
  double launch_speed_ = 0.0;
  physics::Vec3 catch_ = physics::Vec3::Zero();  // hand point at the catch
  physics::Quat R_catch_ = physics::Quat::Identity();
  ThrowMotion throw_;
  // Chooses throw_, launch_speed_ and q_start_ for a ball at `offset` from the hand point.
  void PlanThrow(const physics::Vec3& offset, const Eigen::VectorXd& seed);
  // Whether the ball's free flight from (ball, v) passes the aim's y high enough.
  bool WillReach(const physics::Vec3& ball, const physics::Vec3& v) const;

  Eigen::VectorXd q0_, q_catch_;      // joints at Reset and at the catch
  Eigen::VectorXd q_held_, q_start_;  // joints at the wind-up's ends
};

}  // namespace sb::tasks
