#pragma once
// A hitting controller for jaco-hit whose action is a function of the 39-d observation alone:
// ScriptedHit's catch on the palm, wind-up and throw at the target (tasks/jaco_scripted_hit.h),
// with the phase read from the state instead of a clock, as tasks::StatelessToss does for the
// toss. Why: a residual policy's base controller (network.base_controller = "stateless-hit",
// tasks/jaco_action_priors.h) sees one observation and keeps no state; Act is const, so worker
// threads share one instance. The throw's line and the joints at its start are ScriptedHit's
// plan for a nominal episode, made once at construction.
//
// Phases (first that applies):
//   flight: the ball flies toward the wall, away from the hand or high enough to reach the aim:
//           the fingers open and the hand brakes;
//   throw:  the ball is on the palm and the arm at the throw's start (or the ball already moves
//           along the line): the hand accelerates along the line;
//   windup: the ball is held: in joint space to the throw's start;
//   close:  the ball is at the palm: the fingers close;
//   catch:  in joint space to the pose with the palm up below where the ball's free fall goes
//           through the catch height.
#include <Eigen/Core>

#include "physics/types.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted_toss.h"

namespace sb::tasks {

// Defaults: a random search on seeds 1-40 (docs/tasks_jaco.md, "the stateless hit").
struct StatelessHitConfig {
  double catch_height = 1.0;       // m, ball centre where it meets the palm
  double palm_offset = 0.085;      // m, hand point below the ball centre at the meeting
  double catch_joint_step = 3.38;  // rad (norm over the arm joints) of the catch's target ahead
  double windup_joint_step = 1.0;  // rad (norm) of the wind-up's target ahead
  double gain_scale = 1.81;        // of the PD gains
  double grip = 0.98;              // finger control while holding
  double close_distance = 0.077;   // m, ball to hand point that closes the fingers
  double closed_angle = 0.15;      // rad, mean finger angle that counts as closed
  double palm_distance = 0.1025;   // m, ball to hand point while on the palm
  double start_tol = 0.132;        // rad (norm) from the throw's start joints that counts as there
  double throw_lead = 0.05;        // m, the throw's position target ahead of the hand
  double throw_grip = -1.0;        // finger control while throwing
  double line_gain = 0.0;          // of the ball's speed across the line, taken off the command
  double side_gain = 1.0;          // of the ball's sideways speed error to the aim, added to it
  double moving_speed = 0.6;       // m/s of the ball along the line that counts as thrown
  double accel = 23.7;             // m/s^2 of the commanded hand, ahead of the ball's speed
  double brake = 419.0;            // m/s^2 after the release
  double aim_x = 0.353, aim_y = 1.783, aim_z = 1.338;  // m, the aim (the target is (0.4, 2, 1.2))
  double release_margin = 0.125;  // m: lets go once the free flight passes the aim's plane no
                                  // lower than this below the aim
};

class StatelessHit {
 public:
  enum Phase { kCatch, kClose, kWindup, kThrow, kFlight };

  explicit StatelessHit(const JacoKinematics& kinematics, const StatelessHitConfig& config = {});

  // The action (9 x 1) for this 39-d observation; keeps no state between calls. phase: where
  // the decision fell, if wanted.
  Eigen::VectorXd Act(const Eigen::VectorXd& obs, Phase* phase = nullptr) const;

 private:
  const JacoKinematics* kin_;
  StatelessHitConfig c_;
  ThrowMotion throw_;          // the line, ScriptedHit's for a nominal episode
  Eigen::VectorXd start_q_;    // joints (9 x 1) at the line's start
  Eigen::VectorXd catch_q_;    // joints (9 x 1) at the nominal catch, the catch IK's seed
  double launch_speed_ = 0.0;  // m/s, the line's planned launch speed
};

}  // namespace sb::tasks
