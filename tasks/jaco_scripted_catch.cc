#include "tasks/jaco_scripted_catch.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "common/error.h"
#include "tasks/jaco_joint_pd.h"

namespace sb::tasks {

using physics::Quat;
using physics::Vec3;

ScriptedCatch::ScriptedCatch(const JacoKinematics& kinematics, const ScriptedCatchConfig& config)
    : ScriptedJacoController("ScriptedCatch", kinematics, config) {}

void ScriptedCatch::Reset(const Eigen::VectorXd& obs) {
  CheckObservation(obs);
  StartAt(obs);
  steps_ = 0;
  closing_ = false;
  // the box is met where its free flight falls through the intercept height
  const Vec3 box = obs.segment<3>(9), v = obs.segment<3>(25);
  const double t = FallThroughTime(box.z(), v.z(), config_.intercept_height);
  intercept_step_ = t / kScriptedDt;
  // the fingers pointing back up the flight path there
  R_ = MeetingRotation(FlightVelocity(v, t), R0_);
  target_ = FlightPoint(box, v, t);
}

Eigen::VectorXd ScriptedCatch::Act(const Eigen::VectorXd& obs) {
  CheckObservation(obs);
  const Eigen::VectorXd q = obs.head(9), qd = obs.segment(16, 9);
  ++steps_;
  const double s = std::min(1.0, steps_ / double(config_.travel_steps));
  const Vec3 target = hand0_ + s * (target_ - hand0_);
  Eigen::VectorXd q_des;
  kin_->SolveHandPose(target, R0_.slerp(s, R_), q_ik_, &q_des, 30);
  q_ik_ = q_des;

  Eigen::VectorXd a(9);
  ArmPdControls(*kin_, q, qd, q_des, config_.gain_scale, &a);
  const Vec3 box = obs.segment<3>(9), hand = obs.segment<3>(46);
  if ((box - hand).norm() < config_.close_distance ||
      steps_ > intercept_step_ + config_.close_after_steps)
    closing_ = true;
  for (int i = 6; i < 9; ++i)
    a[i] = closing_ ? config_.grip : FingerHoldControl(config_.preshape, q[i], qd[i]);
  return a;
}

}  // namespace sb::tasks
