#pragma once
// A tossing controller for jaco-toss whose action is a function of the 39-d observation alone:
// ScriptedToss's side grasp and straight-up throw (tasks/jaco_scripted_toss.h), with the phase
// read from the state instead of a clock, as tasks::StatelessPick does for the pick. Why: a
// residual policy's base controller (network.base_controller = "stateless-toss",
// tasks/jaco_action_priors.h) sees one observation and keeps no state; Act is const, so worker
// threads share one instance. docs/tasks_jaco.md ("the stateless toss") has its measurements.
//
// Phases (first that applies):
//   flight: the ball is in the air and away from the hand, or its free flight (or the next
//           step's, from the observed acceleration) reaches the release apex: fingers open, the
//           hand brakes and moves sideways away from the ball;
//   throw:  the ball is held and the arm is at the throw's start (or the ball rises fast): the
//           hand accelerates up a line aimed, with feedback on the ball's own lateral speed, to
//           land it on the target, coasting once the apex is near;
//   lift:   the ball is held: in joint space to the throw's start, a fixed pose with the
//           fingers up (the IK cannot turn the fingers up from the side grasp);
//   close, insert, travel: the pick's (tasks/jaco_stateless_pick.h), for the ball, each target a
//           "carrot" a fixed distance ahead of the hand.
#include <Eigen/Core>

#include "physics/types.h"

#include "tasks/jaco_kinematics.h"

namespace sb::tasks {

// Defaults: a random search on seeds 1-40 (docs/tasks_jaco.md, "the stateless toss").
struct StatelessTossConfig {
  // the grasp: ScriptedToss's side grasp of the 4 cm ball (hand frame)
  double grasp_dx = 0.0157, grasp_dy = -0.027, grasp_dz = 0.01;  // m
  double approach_dist = 0.07;   // m, pre-grasp back-off along the hand's +z (inside the 0.1 m
                                 // "in hand" sphere, which the reference ends the episode on
                                 // leaving once entered)
  double grip = 1.0;             // finger control while closed
  double gain_scale = 2.65;      // of the joint PD gains (tasks/jaco_joint_pd.h)
  double carrot_travel = 0.23;   // m ahead of the hand
  double carrot_insert = 0.052;  // m
  double rot_step = 1.0;         // of the rotation still to turn, per carrot of the way (travel)
  double corridor = 0.03;        // m from the pre-grasp line to count as inserting
  double rot_ok = 0.35;          // rad of rotation error allowed to insert
  double at_grasp = 0.03;        // m from the grasp point to close
  double closed_angle = 0.3;     // rad, mean finger angle that counts as closed on the ball
  double held_dist = 0.06;       // m, hand point to ball centre while held
  // the lift, in joint space to the throw's start
  double lift_joint_step = 0.887;  // rad (norm over the arm joints) of the target ahead
  double throw_joint_tol = 0.25;   // rad (norm) from the throw's start joints that counts as there
  // the throw
  double throw_start = 0.252;              // m, hand point height where the throw starts
  double throw_x = 0.4, throw_y = 0.3;     // m, and where (over the ball's start: a fixed anchor)
  double throw_start_tol = 0.03;           // m below it that counts as there
  double apex = 2.0;                       // m, the required apex (jaco-toss max_height)
  double land_x = 0.4, land_y = 0.3;       // m, where the ball must come down
  double aim_dx = -0.172, aim_dy = 0.056;  // m, the aim's measured offset from land_x, land_y
  double land_height = 0.7;                // m, where the landing is judged (falling through it)
  double aim_gain = 1.15;                  // of the ball's lateral speed error, added to the aim
  double accel = 60.0;                     // m/s^2 of the commanded hand, ahead of the ball's speed
  double max_speed = 7.0;                  // m/s of the commanded hand
  double throw_lead = 0.05;                // m, the throw's position target ahead of the hand
  double cruise_apex = 2.27;               // m, the free-flight apex of the throw's cruise speed
  double cruise_gain = 0.53;  // of the speed still missing to the cruise, commanded per step
  double coast_band = 0.063;  // m below the release's apex where the hand stops speeding up
  double throw_grip = 1.0;    // finger control while throwing
  // the release
  double release_margin = 0.14;  // m: lets go once the ball's free flight reaches apex - this
  double release_band = 0.3;     // m below that: still let go once the ball flies free
  double release_height = 0.5;   // m: or once the ball is this high
  double escape = 0.15;          // m, sideways away from the ball, once let go
  double brake = 300.0;          // m/s^2, the hand's deceleration once the ball is let go
};

class StatelessToss {
 public:
  enum Phase { kTravel, kInsert, kClose, kLift, kThrow, kFlight };

  explicit StatelessToss(const JacoKinematics& kinematics, const StatelessTossConfig& config = {});

  // The action (9 x 1) for this 39-d observation; keeps no state between calls. phase: where
  // the decision fell, if wanted.
  Eigen::VectorXd Act(const Eigen::VectorXd& obs, Phase* phase = nullptr) const;

 private:
  const JacoKinematics* kin_;
  StatelessTossConfig c_;
  Eigen::VectorXd throw_q_;  // joints (9 x 1) at the throw's start, fingers up
  physics::Quat throw_R_;    // the hand's rotation there, held through the throw
};

}  // namespace sb::tasks
