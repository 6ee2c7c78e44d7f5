#include "tasks/jaco_stateless_catch.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "tasks/jaco_joint_pd.h"
#include "tasks/jaco_scripted.h"

namespace sb::tasks {

using physics::Quat;
using physics::Vec3;

namespace {

// When a body at p moving with horizontal velocity (vx, vy) comes within horizontal distance r of
// the vertical through the origin (the arm's base): the earlier root of |p + v t| = r, 0 if it is
// within r already, and infinity if it never comes that near.
double RadiusTime(const Vec3& p, const Vec3& v, double r) {
  const double a = v.x() * v.x() + v.y() * v.y();
  const double b = 2 * (p.x() * v.x() + p.y() * v.y());
  const double c = p.x() * p.x() + p.y() * p.y() - r * r;
  if (c <= 0.0) return 0.0;
  const double disc = b * b - 4 * a * c;
  if (a < 1e-12 || disc < 0.0 || b >= 0.0) return std::numeric_limits<double>::infinity();
  return (-b - std::sqrt(disc)) / (2 * a);
}

}  // namespace

StatelessCatch::StatelessCatch(const JacoKinematics& kinematics, const StatelessCatchConfig& config)
    : kin_(&kinematics), c_(config) {
  // the intercept of the reference's middle throw (tasks.md 7.2: box velocity about
  // (1.07, -3.91, -0.49) m/s from about (0, 1.97, 1.47) m), solved from the arm at rest
  const Vec3 box(0.0, 1.97, 1.47), v(1.07, -3.91, -0.49);
  const double t = FallThroughTime(box.z(), v.z(), c_.intercept_height);
  const Vec3 meet = FlightPoint(box, v, t);
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(9);
  const Quat R = MeetingRotation(FlightVelocity(v, t), kin_->HandRotation(rest));
  kin_->SolveHandPose(meet, R, rest, &seed_q_, 200);
}

Eigen::VectorXd StatelessCatch::Act(const Eigen::VectorXd& obs, Phase* phase) const {
  SB_CHECK(obs.size() == 49, "StatelessCatch needs the 49-d observation, got " << obs.size());
  const Eigen::VectorXd q = obs.head(9), qd = obs.segment(16, 9);
  const Vec3 box = obs.segment<3>(9), v = obs.segment<3>(25), hand = obs.segment<3>(46);
  const Eigen::VectorXd qd_des = Eigen::VectorXd::Zero(9);
  Phase at = kIntercept;
  Eigen::VectorXd q_des = q;
  double finger = std::nan("");  // NaN: hold the fingers open
  if ((box - hand).norm() < c_.close_distance) {
    at = kHold;
    finger = c_.grip;
  } else {
    const double t = std::min(FallThroughTime(box.z(), v.z(), c_.intercept_height),
                              RadiusTime(box, v, c_.intercept_radius));
    const Vec3 meet = FlightPoint(box, v, t);
    const Quat R = MeetingRotation(FlightVelocity(v, t), kin_->HandRotation(q));
    Eigen::VectorXd q_meet;
    kin_->SolveHandPose(meet, R, seed_q_, &q_meet, 50);
    q_des = JointCarrot(q, q_meet, c_.joint_step);
    if (t <= 0.0) {
      at = kLate;
      finger = c_.grip;
    }
  }
  if (phase != nullptr) *phase = at;
  return JacoPdControls(*kin_, q, qd, q_des, qd_des, c_.gain_scale, finger);
}

}  // namespace sb::tasks
