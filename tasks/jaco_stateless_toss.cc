#include "tasks/jaco_stateless_toss.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "tasks/jaco_joint_pd.h"
#include "tasks/jaco_scripted.h"

namespace sb::tasks {

using physics::Quat;
using physics::Vec3;

namespace {

// A rotation at most `step` rad from R on the way to `goal`.
Quat TurnToward(const Quat& R, const Quat& goal, double step) {
  const double err = R.angularDistance(goal);
  return R.slerp(err > 1e-9 ? std::min(1.0, step / err) : 1.0, goal);
}

// Arm joints with the hand up at about (0.41, 0.30, 0.39): ScriptedToss's joints at its
// release (seed 1), the IK seed of the throw's start.
constexpr double kThrowSeed[6] = {0.171, -0.312, 0.386, 0.180, 0.365, -0.958};

}  // namespace

StatelessToss::StatelessToss(const JacoKinematics& kinematics, const StatelessTossConfig& config)
    : kin_(&kinematics), c_(config), throw_q_(Eigen::VectorXd::Zero(9)) {
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(9);
  for (int i = 0; i < 6; ++i) seed[i] = kThrowSeed[i];
  throw_R_ = kin_->HandRotation(seed);  // a rotation the arm reaches there
  kin_->SolveHandPose(Vec3(c_.throw_x, c_.throw_y, c_.throw_start), throw_R_, seed, &throw_q_, 200);
}

Eigen::VectorXd StatelessToss::Act(const Eigen::VectorXd& obs, Phase* phase) const {
  SB_CHECK(obs.size() == 39, "StatelessToss needs the 39-d observation, got " << obs.size());
  const Eigen::VectorXd q = obs.head(9), qd = obs.segment(12, 9);
  const Vec3 ball = obs.segment<3>(9), ball_v = obs.segment<3>(21);
  const Vec3 hand = kin_->HandPoint(q);
  const Quat Rh = kin_->HandRotation(q);
  const double yaw = std::atan2(ball.y(), ball.x());  // the fingers point away from the base
  const Quat R_side = HandAt(yaw, M_PI / 2);
  const Vec3 grasp = ball + R_side * Vec3(c_.grasp_dx, c_.grasp_dy, c_.grasp_dz);
  const Vec3 pre = grasp + R_side * Vec3(0, 0, c_.approach_dist);
  const double to_ball = (hand - ball).norm();
  const bool closed = (q[6] + q[7] + q[8]) / 3 > c_.closed_angle;
  const bool held = closed && to_ball < c_.held_dist;
  // the apex of the ball's free flight from here, and from the next step's state (the
  // observation's acceleration): the release is the step whose apex is the nearer to the aim
  const auto apex_of = [](double z, double vz) {
    return z + std::max(0.0, vz) * std::max(0.0, vz) / (2 * kScriptedGravity);
  };
  const double ball_az = obs[35];
  const double apex = apex_of(ball.z(), ball_v.z());
  const double apex_next =
      apex_of(ball.z() + ball_v.z() * kScriptedDt, ball_v.z() + ball_az * kScriptedDt);
  const double release_at = c_.apex - c_.release_margin;
  const bool launched =
      ball_v.z() > 1.0 &&
      (apex >= release_at || ball.z() >= c_.release_height ||
       (apex_next > release_at && release_at - apex < apex_next - release_at) ||
       (ball_az < -0.5 * kScriptedGravity && apex >= release_at - c_.release_band));  // free

  Phase at = kTravel;
  Vec3 target = hand;
  Quat rot = R_side;
  Eigen::VectorXd qd_des = Eigen::VectorXd::Zero(9);
  Eigen::VectorXd q_joint;       // a joint-space target, if the phase sets one (else IK of target)
  double finger = std::nan("");  // NaN: hold the fingers open
  if (ball.z() > 0.1 && (to_ball > 0.1 || launched)) {
    at = kFlight;  // let go, brake, and back out of the ball's way
    // why: a hand stopped at once drags the ball in the opening fingers (measured: apexes
    // 0.4 m short); braking at c_.brake lets the fingers open while the ball leaves
    const Vec3 v_cmd = Braked(HandVelocity(*kin_, q, qd), c_.brake);
    // sideways out of the ball's way (away from it), where it flies on up
    Vec3 away(hand.x() - ball.x(), hand.y() - ball.y(), 0);
    away = away.norm() > 1e-6 ? Vec3(away.normalized()) : Vec3(-std::cos(yaw), -std::sin(yaw), 0);
    target = hand + v_cmd * kScriptedDt + away * c_.escape;
    rot = Rh;
    MovingJointTargets(*kin_, target, target + v_cmd * kScriptedDt, rot, q, &q_joint, &qd_des);
    finger = -1.0;
  } else if (held && (ArmDistance(q, throw_q_) < c_.throw_joint_tol ||
                      (ball_v.z() > 1.0 && hand.z() >= c_.throw_start - c_.throw_start_tol))) {
    at = kThrow;
    // up at the speed for the apex, tilted to come down over the target
    const double up = std::sqrt(2 * kScriptedGravity * std::max(0.1, c_.apex - ball.z()));
    // the lateral speed that lands the ball on the target from here, with feedback on the
    // ball's own (the arm's line leans: the hand's lateral motion is not the commanded one)
    const double flight = std::max(0.2, FallThroughTime(ball.z(), up, c_.land_height));
    const Eigen::Vector2d aim = (Eigen::Vector2d(c_.land_x + c_.aim_dx, c_.land_y + c_.aim_dy) -
                                 Eigen::Vector2d(ball.x(), ball.y())) /
                                flight;
    const Eigen::Vector2d lateral =
        aim + c_.aim_gain * (aim - Eigen::Vector2d(ball_v.x(), ball_v.y()));
    const Vec3 dir = Vec3(lateral.x(), lateral.y(), up).normalized();
    // the commanded speed ramps up to a cruise whose free flight would end a little above the
    // release's threshold, so the predicted apex crosses it slowly: why: while the hand still
    // accelerates, the apex grows by about 0.25 m per env step, more than the task's +-0.1 m
    const double cruise =
        std::sqrt(2 * kScriptedGravity * std::max(0.05, c_.cruise_apex - ball.z())) / dir.z();
    const double along = std::max(0.0, ball_v.dot(dir));
    // near the release the hand coasts (no speed added), so the apex grows by the height
    // gained per step only and the release can hit the aim
    const bool coast = apex_next >= release_at - c_.coast_band;
    const double speed = coast ? along
                               : std::min({c_.max_speed, cruise,
                                           along + std::min(c_.accel * kScriptedDt,
                                                            c_.cruise_gain * (cruise - along))});
    // why: the PD needs a target ahead of the hand to push it faster (ScriptedToss's
    // commanded line runs ahead of the hand the same way)
    const double lead_left = coast ? 0.0 : std::max(0.0, 1.0 - along / cruise);
    target = hand + dir * (speed * kScriptedDt + c_.throw_lead * lead_left);
    rot = throw_R_;
    MovingJointTargets(*kin_, target, target + dir * speed * kScriptedDt, rot, q, &q_joint,
                       &qd_des);
    finger = c_.throw_grip;
  } else if (held) {
    at = kLift;
    // in joint space, to the throw's start (a fixed pose with the fingers up). why: the IK
    // cannot turn the fingers up from the side grasp: from the grasp's joints the damped
    // least squares makes no progress on that rotation (measured: the error grows linearly
    // along any path), so the move goes through joint space, as ScriptedHit's wind-up does
    q_joint = JointCarrot(q, throw_q_, c_.lift_joint_step);
    finger = c_.grip;
  } else if ((hand - grasp).norm() < c_.at_grasp || (closed && to_ball < c_.held_dist + 0.02)) {
    at = kClose;
    target = grasp;
    finger = c_.grip;
  } else {
    const Vec3 axis = (grasp - pre).normalized();
    const double along = (hand - pre).dot(axis);
    const double lateral = (hand - pre - along * axis).norm();
    const double rot_err = Rh.angularDistance(R_side);
    if (lateral < c_.corridor && along > -0.02 && rot_err < c_.rot_ok) {
      at = kInsert;
      target = Carrot(pre + std::max(along, 0.0) * axis, grasp, c_.carrot_insert);
    } else {
      at = kTravel;
      target = Carrot(hand, pre, c_.carrot_travel);
      // why: the rotation turns in proportion to the way still to go, as ScriptedToss's
      // straight reach does; turning first lands the IK on a branch that cannot reach the grasp
      const double to_go = (pre - hand).norm();
      rot = TurnToward(
          Rh, R_side,
          c_.rot_step * rot_err * std::min(1.0, c_.carrot_travel / std::max(to_go, 1e-9)));
    }
  }
  // IK seeded with the current joints, so the answer depends on the observation only
  Eigen::VectorXd q_des = q_joint;
  if (q_des.size() == 0) kin_->SolveHandPose(target, rot, q, &q_des, 30);
  if (phase != nullptr) *phase = at;
  return JacoPdControls(*kin_, q, qd, q_des, qd_des, c_.gain_scale, finger);
}

}  // namespace sb::tasks
