#pragma once
// What the scripted Jaco controllers (pick, catch, toss, hit) share: the kinematics they plan on,
// their config, the IK seed, the hand's point and rotation at Reset, the check of the
// observation they read, the step and gravity of their free-flight plans, a flight's fall
// through a height, its point and velocity and the hand rotation that meets it, straight-line
// moves and the phase clock.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "common/error.h"
#include "physics/types.h"
#include "tasks/jaco_kinematics.h"

namespace sb::tasks {

constexpr double kScriptedDt = 0.008;  // s per env step: frame_skip 4 x 2 ms
constexpr double kScriptedGravity = 9.81;
constexpr double kScriptedHalfG = -0.5 * kScriptedGravity;  // z(t) = z0 + vz t + kScriptedHalfG t^2

// When a free flight from height z with vertical speed vz goes through height h: the later root
// of z + vz t - g t^2 / 2 = h (the body may still be rising), or 0 for one already below h.
inline double FallThroughTime(double z, double vz, double h) {
  const double a = kScriptedHalfG, b = vz, c = z - h;
  const double disc = b * b - 4 * a * c;
  return disc > 0 ? std::max(0.0, (-b - std::sqrt(disc)) / (2 * a)) : 0.0;
}

// A free flight from p with velocity v, t seconds on (gravity only): its point and its velocity.
inline physics::Vec3 FlightPoint(const physics::Vec3& p, const physics::Vec3& v, double t) {
  return physics::Vec3(p + v * t + physics::Vec3(0, 0, kScriptedHalfG * t * t));
}
inline physics::Vec3 FlightVelocity(const physics::Vec3& v, double t) {
  return physics::Vec3(v + physics::Vec3(0, 0, -kScriptedGravity * t));
}

// The hand rotation that meets a body flying with velocity v (the catches): its +z (palm to
// wrist) along v, so the fingers point back up the flight path, and its closing axis x
// horizontal. `otherwise` when v is too short or vertical to fix x.
inline physics::Quat MeetingRotation(const physics::Vec3& v, const physics::Quat& otherwise) {
  if (v.norm() < 1e-6) return otherwise;
  const physics::Vec3 z = v.normalized();
  const physics::Vec3 x_raw = physics::Vec3::UnitZ().cross(z);
  if (x_raw.norm() < 1e-6) return otherwise;
  const physics::Vec3 x = x_raw.normalized();
  Eigen::Matrix3d axes;
  axes << x, z.cross(x), z;
  return physics::Quat(axes);
}

// The point a fraction s of the way from a to b, s clamped to [0, 1] (a straight-line move).
inline physics::Vec3 Lerp(const physics::Vec3& a, const physics::Vec3& b, double s) {
  return physics::Vec3(a + std::clamp(s, 0.0, 1.0) * (b - a));
}

// The scripted pick's hand rotation: yaw about the vertical, the fingers pitched from down (0)
// through horizontal (pi/2) to up (pi), closing across the object (toss, stateless toss).
inline physics::Quat HandAt(double yaw, double pitch) {
  using physics::Quat;
  using physics::Vec3;
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) *
         Quat(Eigen::AngleAxisd(-pitch, Vec3::UnitY())) *
         Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
}

// The point at most d from `from` on the way to `to` (a "carrot" target ahead of the hand).
inline physics::Vec3 Carrot(const physics::Vec3& from, const physics::Vec3& to, double d) {
  const physics::Vec3 v = to - from;
  return physics::Vec3(v.norm() <= d ? to : physics::Vec3(from + v.normalized() * d));
}

// The distance (rad, Euclidean over the six arm joints, each the short way round) of a from b.
inline double ArmDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double d2 = 0.0;
  for (int i = 0; i < 6; ++i) d2 += std::pow(std::remainder(a[i] - b[i], 2 * M_PI), 2);
  return std::sqrt(d2);
}

// q (9 x 1) moved toward `goal` over the six arm joints (each the short way round) by at most
// `step` rad in norm: a joint-space target ahead of the arm.
inline Eigen::VectorXd JointCarrot(const Eigen::VectorXd& q, const Eigen::VectorXd& goal,
                                   double step) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(q.size());
  for (int i = 0; i < 6; ++i) d[i] = std::remainder(goal[i] - q[i], 2 * M_PI);
  const double n = d.norm();
  if (n > step) d *= step / n;
  return q + d;
}

// The hand point's velocity (m/s) at joints q and rates qd, by a finite difference.
inline physics::Vec3 HandVelocity(const JacoKinematics& kin, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd) {
  Eigen::VectorXd q_ahead = q;
  for (int i = 0; i < 6; ++i) q_ahead[i] += qd[i] * 1e-3;
  return physics::Vec3((kin.HandPoint(q_ahead) - kin.HandPoint(q)) / 1e-3);
}

// v slowed by `brake` m/s^2 over one env step (to rest, not beyond).
inline physics::Vec3 Braked(const physics::Vec3& v, double brake) {
  const double speed = v.norm();
  return speed > 1e-6 ? physics::Vec3(v * std::max(0.0, 1.0 - brake * kScriptedDt / speed))
                      : physics::Vec3::Zero();
}

// Joint targets (9 x 1) for the hand point at p_now and their rates toward p_next one env step
// later, rotation R, the IK seeded with q: a moving target for ArmPdRateControls.
inline void MovingJointTargets(const JacoKinematics& kin, const physics::Vec3& p_now,
                               const physics::Vec3& p_next, const physics::Quat& R,
                               const Eigen::VectorXd& q, Eigen::VectorXd* q_des,
                               Eigen::VectorXd* qd_des) {
  Eigen::VectorXd q_next;
  kin.SolveHandPose(p_now, R, q, q_des, 30);
  kin.SolveHandPose(p_next, R, *q_des, &q_next, 30);
  *qd_des = (q_next - *q_des) / kScriptedDt;
}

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

// Where a controller that runs through phases (pick, toss, hit) is: its phase, and the env steps
// counted since it entered it.
template <class Phase>
class PhaseClock {
 public:
  explicit PhaseClock(Phase first) : phase_(first) {}
  Phase phase() const { return phase_; }
  int steps() const { return steps_; }
  void Tick() { ++steps_; }
  void Enter(Phase next) {
    phase_ = next;
    steps_ = 0;
  }

 private:
  Phase phase_;
  int steps_ = 0;
};

}  // namespace sb::tasks
