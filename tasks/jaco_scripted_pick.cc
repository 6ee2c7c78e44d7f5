#include "tasks/jaco_scripted_pick.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "tasks/jaco_joint_pd.h"

namespace sb::tasks {

using physics::Quat;
using physics::Vec3;

ScriptedPick::ScriptedPick(const JacoKinematics& kinematics, const ScriptedPickConfig& config)
    : ScriptedJacoController("ScriptedPick", kinematics, config) {}

void ScriptedPick::Reset(const Eigen::VectorXd& obs) {
  CheckObservation(obs);
  cube0_ = obs.segment<3>(9);
  // the cube's yaw from its quaternion (w, x, y, z), folded to [-pi/4, pi/4]
  const Quat q(obs[12], obs[13], obs[14], obs[15]);
  const Vec3 x = q.normalized() * Vec3::UnitX();
  yaw_ = std::atan2(x.y(), x.x());
  yaw_ = std::remainder(yaw_, M_PI / 2);
  clock_.Enter(kTravel);
  StartAt(obs);
}

Eigen::VectorXd ScriptedPick::Act(const Eigen::VectorXd& obs) {
  CheckObservation(obs);
  const Eigen::VectorXd q = obs.head(9), qd = obs.segment(16, 9);
  // hand rotation: yaw with the cube, pitch the fingers from down (0) to horizontal (pi/2), and
  // the closing direction (hand x) across the cube's y faces
  const Quat R = Quat(Eigen::AngleAxisd(yaw_, Vec3::UnitZ())) *
                 Quat(Eigen::AngleAxisd(-config_.pitch, Vec3::UnitY())) *
                 Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  const Vec3 grasp = cube0_ + R * Vec3(config_.grasp_dx, config_.grasp_dy, config_.grasp_dz);
  const Vec3 pre = grasp + R * Vec3(0, 0, config_.approach_dist);
  const Vec3 high(pre.x(), pre.y(), std::max(pre.z(), config_.safe_height));
  const Vec3 lifted = grasp + Vec3(0, 0, config_.lift_height - cube0_.z());

  clock_.Tick();
  Vec3 target = pre;
  Quat rot = R;
  double finger = std::nan("");  // NaN: hold the pre-shape
  const int n = config_.travel_steps;
  switch (clock_.phase()) {
    case kTravel: {
      // at a safe height to above the pre-grasp while turning the hand, then down to it
      const double s = clock_.steps() / double(n);
      const Vec3 start(hand0_.x(), hand0_.y(), std::max(hand0_.z(), config_.safe_height));
      target = s < 1.0 ? Lerp(start, high, s) : Lerp(high, pre, s - 1.0);
      rot = R0_.slerp(std::min(s, 1.0), R);
      if (clock_.steps() >= 2 * n + 10) clock_.Enter(kInsert);
      break;
    }
    case kInsert:
      target = Lerp(pre, grasp, clock_.steps() / double(config_.insert_steps));
      if (clock_.steps() >= config_.insert_steps + 5) clock_.Enter(kClose);
      break;
    case kClose:
      target = grasp;
      finger = config_.grip;
      if (clock_.steps() >= config_.close_steps) clock_.Enter(kLift);
      break;
    case kLift:
      target = Lerp(grasp, lifted, clock_.steps() / double(config_.lift_steps));
      finger = config_.grip;
      if (clock_.steps() >= config_.lift_steps) clock_.Enter(kHold);
      break;
    case kHold:
      target = lifted;
      finger = config_.grip;
      break;
  }
  Eigen::VectorXd q_des;
  kin_->SolveHandPose(target, rot, q_ik_, &q_des, 30);
  q_ik_ = q_des;

  // joint PD plus gravity compensation, in torque, then per-actuator control
  Eigen::VectorXd a(9);
  ArmPdControls(*kin_, q, qd, q_des, config_.gain_scale, &a);
  for (int i = 6; i < 9; ++i)
    a[i] = std::isnan(finger) ? FingerHoldControl(config_.preshape, q[i], qd[i]) : finger;
  return a;
}

}  // namespace sb::tasks
