#pragma once
// What the scripted Jaco controllers (pick, catch, toss, hit) share: the kinematics they plan on,
// their config, the IK seed, the hand's point and rotation at Reset, the check of the
// observation they read, and the step and gravity of their free-flight plans.
#include <Eigen/Core>

#include "common/error.h"
#include "physics/types.h"
#include "tasks/jaco_kinematics.h"

namespace sb::tasks {

constexpr double kScriptedDt = 0.008;  // s per env step: frame_skip 4 x 2 ms
constexpr double kScriptedGravity = 9.81;

// Config: the controller's tuning. kObsDim: the observation it reads (49 with the object's
// rotation, 39 without; tasks.md 6).
template <class Config, int kObsDim>
class ScriptedJacoController {
 protected:
  ScriptedJacoController(const char* name, const JacoKinematics& kinematics, const Config& config)
      : name_(name), kin_(&kinematics), config_(config), q_ik_(Eigen::VectorXd::Zero(9)) {}

  void CheckObservation(const Eigen::VectorXd& obs) const {
    SB_CHECK(obs.size() == kObsDim,
             name_ << " needs the " << kObsDim << "-d observation, got " << obs.size());
  }
  // Reset's start: the joints of `obs` seed the next IK; the hand's point and rotation there.
  void StartAt(const Eigen::VectorXd& obs) {
    q_ik_ = obs.head(9);
    hand0_ = kin_->HandPoint(q_ik_);
    R0_ = kin_->HandRotation(q_ik_);
  }

  const char* name_;
  const JacoKinematics* kin_;
  Config config_;
  Eigen::VectorXd q_ik_;                          // last IK solution (9 x 1), the next one's seed
  physics::Vec3 hand0_ = physics::Vec3::Zero();   // hand point at StartAt (pick, catch, toss)
  physics::Quat R0_ = physics::Quat::Identity();  // hand rotation at Reset
};

}  // namespace sb::tasks
