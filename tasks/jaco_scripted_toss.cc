#include "tasks/jaco_scripted_toss.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/rng.h"
#include "tasks/jaco_joint_pd.h"

namespace sb::tasks {

using physics::Quat;
using physics::Vec3;

void ThrowJointTargets(const JacoKinematics& kin, const ThrowMotion& m, double dt,
                       Eigen::VectorXd* q_ik, Eigen::VectorXd* q_des, Eigen::VectorXd* qd_des) {
  kin.SolveHandPose(m.target(), m.rotation(), *q_ik, q_des, 30);
  Eigen::VectorXd q_next;
  kin.SolveHandPose(m.target() + dt * m.velocity(), m.rotation(), *q_des, &q_next, 30);
  *qd_des = (q_next - *q_des) / dt;
  *q_ik = *q_des;
}

bool ThrowStartJoints(const JacoKinematics& kin, const ThrowMotion& m, double reach,
                      const Eigen::VectorXd& q_now, Eigen::VectorXd* q_start) {
  constexpr double kTolerance = 0.005;
  constexpr int kSeeds = 16;
  Rng rng(1);  // fixed seeds: the same plan for the same state
  double best = 1e9;
  for (int k = 0; k < kSeeds; ++k) {
    Eigen::VectorXd seed = q_now, q;
    if (k > 0)
      for (int i = 0; i < 6; ++i) seed[i] = rng.Uniform(-M_PI, M_PI);
    if (kin.SolveHandPose(m.target(), m.rotation(), seed, &q, 200) > kTolerance) continue;
    // follow the line in steps of 2 cm from there, as the throw will
    Eigen::VectorXd qq = q;
    bool ok = true;
    for (double s = 0.02; s <= reach && ok; s += 0.02)
      ok = kin.SolveHandPose(m.target() + s * m.dir(), m.rotation(), qq, &qq, 30) < kTolerance;
    if (!ok) continue;
    double d = 0;
    for (int i = 0; i < 6; ++i) d += std::abs(std::remainder(q[i] - q_now[i], 2 * M_PI));
    if (d < best) {
      best = d;
      *q_start = q;
    }
  }
  return best < 1e9;
}

ScriptedToss::ScriptedToss(const JacoKinematics& kinematics, const ScriptedTossConfig& config)
    : ScriptedJacoController("ScriptedToss", kinematics, config) {}

void ScriptedToss::Reset(const Eigen::VectorXd& obs) {
  CheckObservation(obs);
  StartAt(obs);
  ball0_ = obs.segment<3>(9);
  yaw_ = std::atan2(ball0_.y(), ball0_.x());  // the fingers point away from the base
  clock_.Enter(kReach);
  release_steps_ = 0;
}

Eigen::VectorXd ScriptedToss::Act(const Eigen::VectorXd& obs) {
  CheckObservation(obs);
  const Eigen::VectorXd q = obs.head(9), qd = obs.segment(12, 9);
  const Vec3 ball = obs.segment<3>(9), ball_v = obs.segment<3>(21);
  const ScriptedTossConfig& c = config_;
  const Quat R_side = HandAt(yaw_, M_PI / 2), R_up = HandAt(yaw_, c.throw_pitch);
  const Vec3 grasp = ball0_ + R_side * Vec3(c.grasp_dx, c.grasp_dy, c.grasp_dz);
  const Vec3 pre = grasp + R_side * Vec3(0, 0, c.approach_dist);
  const Vec3 lifted(grasp.x(), grasp.y(), c.throw_start);
  clock_.Tick();
  if (clock_.phase() == kReach && clock_.steps() > c.reach_steps) clock_.Enter(kInsert);
  if (clock_.phase() == kInsert && clock_.steps() > c.insert_steps) clock_.Enter(kClose);
  if (clock_.phase() == kClose && clock_.steps() > c.close_steps) clock_.Enter(kLift);
  if (clock_.phase() == kLift && clock_.steps() > c.lift_steps) {
    // straight up at the speed that reaches the apex, tilted to come down over the target
    // the hand cruises at the launch speed for the apex from the release height (which
    // depends on the speed: iterated), so that the release is not a matter of one step
    const double z0 = ball.z() - obs[38] + c.throw_start;  // the ball's height at the start
    double v = 5.0;
    for (int it = 0; it < 4; ++it)
      v = std::sqrt(2 * kScriptedGravity * std::max(0.1, c.apex - (z0 + v * v / (2 * c.accel))));
    v *= c.speed_scale;
    // why: the arm's line leans out; the measured lean is taken off the lateral aim
    const Vec3 lateral =
        (Vec3(c.land_x - c.lean_x, c.land_y - c.lean_y, 0) - Vec3(ball.x(), ball.y(), 0)) /
        c.flight_time;
    throw_ = ThrowMotion(lifted, Vec3(lateral.x(), lateral.y(), v), R_up, c.accel,
                         Vec3(lateral.x(), lateral.y(), v).norm(), c.brake);
    clock_.Enter(kThrow);
  }
  if (clock_.phase() == kThrow && ball_v.z() > 1.0 &&
      (ball.z() + ball_v.z() * ball_v.z() / (2 * kScriptedGravity) >= c.apex - c.release_margin ||
       ball.z() >= c.release_height))
    clock_.Enter(kRelease);

  Eigen::VectorXd a(9), q_des, qd_des = Eigen::VectorXd::Zero(9);
  double finger = c.grip;
  switch (clock_.phase()) {
    case kReach:
      kin_->SolveHandPose(Lerp(hand0_, pre, clock_.steps() / double(c.reach_steps)),
                          R0_.slerp(std::min(1.0, clock_.steps() / double(c.reach_steps)), R_side),
                          q_ik_, &q_des, 30);
      finger = std::nan("");
      break;
    case kInsert:
      kin_->SolveHandPose(Lerp(pre, grasp, clock_.steps() / double(c.insert_steps)), R_side, q_ik_,
                          &q_des, 30);
      finger = std::nan("");
      break;
    case kClose:
      kin_->SolveHandPose(grasp, R_side, q_ik_, &q_des, 30);
      break;
    case kLift: {
      const double s = std::min(1.0, clock_.steps() / double(c.lift_steps));
      kin_->SolveHandPose(Lerp(grasp, lifted, s), R_side.slerp(s, R_up), q_ik_, &q_des, 30);
      break;
    }
    case kThrow:
    case kRelease: {
      throw_.Advance(kScriptedDt, clock_.phase() == kRelease);
      if (clock_.phase() == kRelease) ++release_steps_;
      ThrowJointTargets(*kin_, throw_, kScriptedDt, &q_ik_, &q_des, &qd_des);
      if (clock_.phase() == kRelease) {  // out of the ball's way: back toward the base
        const Vec3 away = -Vec3(std::cos(yaw_), std::sin(yaw_), 0) * c.escape *
                          std::min(1.0, release_steps_ / 5.0);
        kin_->SolveHandPose(throw_.target() + away, throw_.rotation(), q_des, &q_des, 30);
      }
      finger = clock_.phase() == kRelease ? -1.0 : c.grip;  // held until the release
      break;
    }
  }
  q_ik_ = q_des;
  ArmPdRateControls(*kin_, q, qd, q_des, qd_des, c.gain_scale, &a);
  for (int i = 6; i < 9; ++i)
    a[i] = std::isnan(finger) ? FingerHoldControl(0.0, q[i], qd[i]) : finger;
  return a;
}

}  // namespace sb::tasks
