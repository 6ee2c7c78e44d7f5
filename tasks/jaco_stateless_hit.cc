#include "tasks/jaco_stateless_hit.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "tasks/jaco_joint_pd.h"
#include "tasks/jaco_scripted.h"
#include "tasks/jaco_scripted_hit.h"

namespace sb::tasks {

using physics::Quat;
using physics::Vec3;

StatelessHit::StatelessHit(const JacoKinematics& kinematics, const StatelessHitConfig& config)
    : kin_(&kinematics), c_(config) {
  // ScriptedHit's plan for a nominal episode: the arm at qpos0, the ball falling over the
  // middle of the reset's range
  ScriptedHitConfig sc;
  sc.catch_height = c_.catch_height;
  sc.palm_offset = c_.palm_offset;
  sc.aim_x = c_.aim_x, sc.aim_y = c_.aim_y, sc.aim_z = c_.aim_z;
  sc.accel = c_.accel, sc.brake = c_.brake;
  ScriptedHit plan(kinematics, sc);
  Eigen::VectorXd obs = Eigen::VectorXd::Zero(39);
  obs.segment<3>(9) = Vec3(0.4, 0.3, 1.8);
  obs.segment<3>(21) = Vec3(0, 0, -2.0);
  obs.segment<3>(36) = kinematics.HandPoint(obs.head(9));
  plan.Reset(obs);
  throw_ = plan.throw_motion();
  start_q_ = plan.start_joints();
  launch_speed_ = plan.launch_speed();
  kin_->SolveHandPose(Vec3(0.4, 0.3, c_.catch_height - c_.palm_offset), PalmFacing(Vec3::UnitZ()),
                      start_q_, &catch_q_, 200);
}

Eigen::VectorXd StatelessHit::Act(const Eigen::VectorXd& obs, Phase* phase) const {
  SB_CHECK(obs.size() == 39, "StatelessHit needs the 39-d observation, got " << obs.size());
  const Eigen::VectorXd q = obs.head(9), qd = obs.segment(12, 9);
  const Vec3 ball = obs.segment<3>(9), ball_v = obs.segment<3>(21);
  const Vec3 hand = kin_->HandPoint(q);
  const double to_ball = (ball - hand).norm();
  const bool closed = (q[6] + q[7] + q[8]) / 3 > c_.closed_angle;
  const bool on_palm = to_ball < c_.palm_distance;
  const Vec3 aim(c_.aim_x, c_.aim_y, c_.aim_z);
  const Vec3 dir = throw_.dir();
  const double along = ball_v.dot(dir);

  Phase at = kCatch;
  Eigen::VectorXd q_des, qd_des = Eigen::VectorXd::Zero(9);
  double finger = std::nan("");  // NaN: hold the fingers open
  if (ball_v.y() > 1.0 && (to_ball > 0.12 || WillReachAim(ball, ball_v, aim, c_.release_margin))) {
    at = kFlight;  // brake along the hand's own motion, fingers open
    const Vec3 v_cmd = Braked(HandVelocity(*kin_, q, qd), c_.brake);
    MovingJointTargets(*kin_, hand + v_cmd * kScriptedDt, hand + 2 * v_cmd * kScriptedDt,
                       kin_->HandRotation(q), q, &q_des, &qd_des);
    finger = -1.0;
  } else if (on_palm && (ArmDistance(q, start_q_) < c_.start_tol || along > c_.moving_speed)) {
    at = kThrow;
    const double speed =
        std::min(1.5 * launch_speed_, std::max(0.0, along) + c_.accel * kScriptedDt);
    // on the fixed line, from the hand's foot on it: why: a target relative to the hand lets the
    // arm's swing carry the ball sideways (its saturated joints bend the motion), and nothing
    // pulls it back; plus feedback on the ball's motion across the line
    const Vec3 start = throw_.target();  // the line's start (the motion is never advanced)
    const double s_now = (hand - start).dot(dir);
    const Vec3 across = ball_v - along * dir;
    // and sideways (x; the line lies in the y-z plane) the speed that puts the ball at the aim's
    // x when it reaches the aim's y, with feedback on the ball's own
    const double to_wall = std::max(0.1, (c_.aim_y - ball.y()) / std::max(0.5, ball_v.y()));
    const double vx_aim = (c_.aim_x - ball.x()) / to_wall;
    const Vec3 v_cmd = dir * speed - c_.line_gain * across +
                       Vec3::UnitX() * (c_.side_gain * (vx_aim - ball_v.x()));
    const Vec3 target = start + dir * (s_now + c_.throw_lead) + v_cmd * kScriptedDt;
    MovingJointTargets(*kin_, target, target + v_cmd * kScriptedDt, throw_.rotation(), q, &q_des,
                       &qd_des);
    finger = c_.throw_grip;
  } else if (on_palm && closed) {
    at = kWindup;
    q_des = JointCarrot(q, start_q_, c_.windup_joint_step);
    finger = c_.grip;
  } else if (to_ball < c_.close_distance) {
    at = kClose;
    q_des = q;
    finger = c_.grip;
  } else {
    at = kCatch;
    // the palm up below where the ball's free fall goes through the catch height
    const double t = FallThroughTime(ball.z(), ball_v.z(), c_.catch_height);
    const Vec3 meet = ball + ball_v * t + Vec3(0, 0, kScriptedHalfG * t * t - c_.palm_offset);
    Eigen::VectorXd q_catch;
    kin_->SolveHandPose(meet, PalmFacing(Vec3::UnitZ()), catch_q_, &q_catch, 50);
    q_des = JointCarrot(q, q_catch, c_.catch_joint_step);
  }
  if (phase != nullptr) *phase = at;
  return JacoPdControls(*kin_, q, qd, q_des, qd_des, c_.gain_scale, finger);
}

}  // namespace sb::tasks
