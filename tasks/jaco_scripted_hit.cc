#include "tasks/jaco_scripted_hit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "common/error.h"
#include "tasks/jaco_joint_pd.h"

namespace sb::tasks {

using physics::Quat;
using physics::Vec3;

namespace {

constexpr double kPalmToBall = 0.07;  // m, hand point to the centre of a ball held palm up

// The arm joints a share s of the way from a to b (each the short way round), eased in and out
// so that a held ball stays in the palm.
Eigen::VectorXd JointPath(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double s) {
  const double w = 0.5 - 0.5 * std::cos(M_PI * std::clamp(s, 0.0, 1.0));
  Eigen::VectorXd q = a;
  for (int i = 0; i < 6; ++i) q[i] += w * std::remainder(b[i] - a[i], 2 * M_PI);
  return q;
}

}  // namespace

Quat PalmFacing(const Vec3& normal, double roll) {
  const Vec3 z = -normal.normalized();
  Vec3 x = Vec3::UnitZ().cross(z);
  x = x.norm() > 1e-6 ? x.normalized() : Vec3::UnitX();
  Eigen::Matrix3d axes;
  axes << x, z.cross(x), z;
  return Quat(axes) * Quat(Eigen::AngleAxisd(roll, Vec3::UnitZ()));
}

double LaunchSpeed(const Vec3& p, const Vec3& aim, double elevation) {
  const double h = (aim - p).head<2>().norm(), dz = aim.z() - p.z();
  const double c = std::cos(elevation), den = 2 * c * c * (h * std::tan(elevation) - dz);
  return den > 0 ? std::sqrt(kScriptedGravity * h * h / den) : std::nan("");
}

ScriptedHit::ScriptedHit(const JacoKinematics& kinematics, const ScriptedHitConfig& config)
    : ScriptedJacoController("ScriptedHit", kinematics, config) {}

void ScriptedHit::Reset(const Eigen::VectorXd& obs) {
  CheckObservation(obs);
  q_ik_ = q0_ = obs.head(9);
  clock_.Enter(kCatch);
  steps_ = 0;
  closed_ = false;
  // the ball is met where its free fall goes through the catch height
  const Vec3 ball = obs.segment<3>(9), v = obs.segment<3>(21);
  const double t = FallThroughTime(ball.z(), v.z(), config_.catch_height);
  catch_ = ball + v * t + Vec3(0, 0, kScriptedHalfG * t * t - config_.palm_offset);
  R_catch_ = PalmFacing(Vec3::UnitZ());
  // why: the palm must face the launch direction, which the arm reaches on another IK branch
  // than a palm-up catch found from the start pose; so the throw's branch is chosen first (for
  // the ball resting on the palm), the catch pose is solved next to it, and the arm moves to
  // it in joint space
  PlanThrow(Vec3(0, 0, kPalmToBall), q_ik_);
  kin_->SolveHandPose(catch_, R_catch_, q_start_, &q_catch_, 200);
}

bool WillReachAim(const Vec3& ball, const Vec3& v, const Vec3& aim, double margin) {
  if (v.y() < 1.0) return false;
  const double t = (aim.y() - ball.y()) / v.y();
  return ball.z() + v.z() * t - 0.5 * kScriptedGravity * t * t >= aim.z() - margin;
}

bool ScriptedHit::WillReach(const Vec3& ball, const Vec3& v) const {
  return WillReachAim(ball, v, Vec3(config_.aim_x, config_.aim_y, config_.aim_z),
                      config_.release_margin);
}

void ScriptedHit::PlanThrow(const Vec3& offset, const Eigen::VectorXd& seed) {
  const Vec3 start(config_.start_x, config_.start_y, config_.start_z);
  const Vec3 aim(config_.aim_x, config_.aim_y, config_.aim_z);
  Vec3 release = start + offset;
  Vec3 dir = Vec3::UnitZ();
  for (int it = 0; it < 3; ++it) {  // the release point depends on the speed, and back
    launch_speed_ = LaunchSpeed(release, aim, config_.elevation);
    const Vec3 h = Vec3(aim.x() - release.x(), aim.y() - release.y(), 0).normalized();
    dir = std::cos(config_.elevation) * h + std::sin(config_.elevation) * Vec3::UnitZ();
    release = start + offset + dir * (launch_speed_ * launch_speed_ / (2 * config_.accel));
  }
  // why: the ball leaves flatter and to the side of the hand's line (the palm lags its turn and
  // the ball rolls on it), so the hand aims off by the measured biases
  const double el = config_.elevation + config_.elevation_bias;
  const Vec3 h = Eigen::AngleAxisd(config_.azimuth_bias, Vec3::UnitZ()) *
                 Vec3(aim.x() - release.x(), aim.y() - release.y(), 0).normalized();
  dir = std::cos(el) * h + std::sin(el) * Vec3::UnitZ();
  const double reach = launch_speed_ * launch_speed_ * (0.5 / config_.accel + 0.5 / config_.brake);
  throw_ =
      ThrowMotion(start, dir, PalmFacing(dir), config_.accel, 1.5 * launch_speed_, config_.brake);
  kin_->SolveHandPose(start, throw_.rotation(), seed, &q_start_, 200);  // if no branch follows
  double best = 1e9;
  for (double roll : {0.0, M_PI / 2, M_PI, -M_PI / 2}) {
    const ThrowMotion m(start, dir, PalmFacing(dir, roll), config_.accel, 1.5 * launch_speed_,
                        config_.brake);
    Eigen::VectorXd q_start;
    if (!ThrowStartJoints(*kin_, m, reach, seed, &q_start)) continue;
    double d = 0;
    for (int i = 0; i < 6; ++i) d += std::abs(std::remainder(q_start[i] - seed[i], 2 * M_PI));
    if (d < best) {
      best = d;
      throw_ = m;
      q_start_ = q_start;
    }
  }
}

Eigen::VectorXd ScriptedHit::Act(const Eigen::VectorXd& obs) {
  CheckObservation(obs);
  const Eigen::VectorXd q = obs.head(9), qd = obs.segment(12, 9);
  const Vec3 ball = obs.segment<3>(9), ball_v = obs.segment<3>(21), hand = obs.segment<3>(36);
  ++steps_;
  clock_.Tick();
  if (!closed_ && (ball - hand).norm() < config_.close_distance) closed_ = true;
  if (clock_.phase() == kCatch && closed_) clock_.Enter(kHold);
  if (clock_.phase() == kHold && clock_.steps() > config_.hold_steps) {
    // replan from where the ball is held, on the branch planned at Reset
    PlanThrow(ball - hand, q_start_);
    q_held_ = q;
    clock_.Enter(kWindup);
  }
  if (clock_.phase() == kWindup && clock_.steps() > config_.windup_steps + config_.settle_steps)
    clock_.Enter(kThrow);
  if (clock_.phase() == kThrow && WillReach(ball, ball_v)) clock_.Enter(kRelease);

  Eigen::VectorXd a(9), q_des, qd_des = Eigen::VectorXd::Zero(9);
  double finger = closed_ ? config_.grip : std::nan("");
  switch (clock_.phase()) {
    case kCatch:
    case kHold:
      q_des = JointPath(q0_, q_catch_, steps_ / double(config_.travel_steps));
      break;
    case kWindup: {
      q_des = JointPath(q_held_, q_start_, clock_.steps() / double(config_.windup_steps));
      q_ik_ = q_start_;
      break;
    }
    case kThrow:
    case kRelease:
      throw_.Advance(kScriptedDt, clock_.phase() == kRelease);
      ThrowJointTargets(*kin_, throw_, kScriptedDt, &q_ik_, &q_des, &qd_des);
      finger = -1.0;  // open: the palm pushes the ball, and it leaves between the fingers
      break;
  }
  ArmPdRateControls(*kin_, q, qd, q_des, qd_des, config_.gain_scale, &a);
  for (int i = 6; i < 9; ++i)
    a[i] = std::isnan(finger) ? FingerHoldControl(0.0, q[i], qd[i]) : finger;
  return a;
}

}  // namespace sb::tasks
