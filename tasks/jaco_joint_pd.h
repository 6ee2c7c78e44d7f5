#pragma once
// The joint-space controller the scripted Jaco controllers share: PD toward IK joint targets
// plus gravity compensation for the six arm joints, turned into per-actuator controls.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "tasks/jaco_kinematics.h"

namespace sb::tasks {

// Writes a[0..5] (of [-1, 1]) from q, qd (9 x 1) and the arm targets q_des[0..5].
// why: the PD torque is held for the whole 8 ms env step (explicit in time), so each joint's
// derivative gain stays below about 0.4 I / dt, with I its rough joint-space inertia (kg m^2:
// 0.2, 0.3, 0.06, 0.02, 0.015, 0.0115 incl. the 0.01 armature); kp = kd^2 / (4 I), critical.
// gain_scale multiplies both gains (fast motions such as a catch want about 2).
inline void ArmPdControls(const JacoKinematics& kin, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& qd, const Eigen::VectorXd& q_des,
                          double gain_scale, Eigen::VectorXd* a) {
  constexpr double kGear[6] = {50, 100, 100, 50, 50, 50};
  constexpr double kKp[6] = {120, 180, 40, 12, 9, 7};        // N*m/rad
  constexpr double kKd[6] = {10, 15, 3.0, 1.0, 0.75, 0.57};  // N*m*s/rad
  const Eigen::VectorXd tau_g = kin.GravityTorque(q, physics::Vec3(0, 0, -9.81));
  for (int i = 0; i < 6; ++i) {
    const double kp = gain_scale * kKp[i];
    const double kd = gain_scale * kKd[i];
    const double err = std::remainder(q_des[i] - q[i], 2 * M_PI);
    (*a)[i] = std::clamp((kp * err - kd * qd[i] + tau_g[i]) / kGear[i], -1.0, 1.0);
  }
}

// ArmPdControls tracking a moving target: the damping acts on the rate error qd_des - qd, so a
// joint following q_des at qd_des feels no drag (the fast throws of the scripted toss and hit).
inline void ArmPdRateControls(const JacoKinematics& kin, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& qd, const Eigen::VectorXd& q_des,
                              const Eigen::VectorXd& qd_des, double gain_scale,
                              Eigen::VectorXd* a) {
  Eigen::VectorXd qd_err = qd;
  for (int i = 0; i < 6; ++i) qd_err[i] = qd[i] - qd_des[i];
  ArmPdControls(kin, q, qd_err, q_des, gain_scale, a);
}

// A finger's control that holds it near angle `target` (rad) while open.
inline double FingerHoldControl(double target, double q, double qd) {
  return std::clamp(1.0 * (target - q) - 0.04 * qd, -1.0, 1.0);
}

// The nine controls of a joint-PD controller: the arm's ArmPdRateControls toward (q_des,
// qd_des), and each finger at `finger`, or held open at 0 rad when it is NaN.
inline Eigen::VectorXd JacoPdControls(const JacoKinematics& kin, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd, const Eigen::VectorXd& q_des,
                                      const Eigen::VectorXd& qd_des, double gain_scale,
                                      double finger) {
  Eigen::VectorXd a(9);
  ArmPdRateControls(kin, q, qd, q_des, qd_des, gain_scale, &a);
  for (int i = 6; i < 9; ++i)
    a[i] = std::isnan(finger) ? FingerHoldControl(0.0, q[i], qd[i]) : finger;
  return a;
}

}  // namespace sb::tasks
