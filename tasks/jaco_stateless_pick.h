#pragma once
// A picking controller for jaco-pick whose action is a function of the observation alone: the
// same grasp geometry, IK and joint PD as tasks::ScriptedPick, but the phase is read from the
// state instead of a clock, and each target is a "carrot" a fixed distance ahead of the hand
// instead of a point interpolated in time from the pose at reset. Why: behaviour cloning can only
// reproduce what the observation determines; ScriptedPick's time-indexed plan is not learnable
// from the 49-d observation (docs/learning_results.md, "Behaviour cloning from the scripted
// pick"). Also the base controller of a residual policy (network.base_controller =
// "stateless-pick", tasks/jaco_action_priors.h), so Act is const and keeps no state: worker
// threads share one instance.
//
// Phases (first that applies): lift (fingers closed and the hand at the grasp point, or the cube
// off the ground); close (hand within at_grasp of the grasp point); insert (hand on the line from
// the pre-grasp to the grasp point, hand rotation within rot_ok); travel (towards the pre-grasp
// through a funnel: the farther away in xy or in rotation, the higher the way point).
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "common/error.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_scripted.h"

namespace sb::tasks {

struct StatelessPickConfig {
  double grip = 0.5;        // finger control while closed (of [-1, 1])
  double preshape = 0.0;    // rad, finger angle held while approaching
  double pitch = M_PI / 2;  // as ScriptedPick: fingers horizontal, closing across y faces
  double grasp_dx = 0.0157, grasp_dy = -0.027, grasp_dz = 0.02;  // m, hand frame
  double approach_dist = 0.10;  // m, pre-grasp back-off along the hand's +z
  double safe_height = 0.25;    // m, the funnel's top
  double funnel = 2.0;          // m of height per m of xy distance to the pre-grasp
  double funnel_rot = 0.3;      // m of height per rad of rotation still to turn
  double lift_height = 0.3;     // m, cube centre height to lift to
  double carrot_travel = 0.16;  // m ahead of the hand (the PD lags: the hand moves ~1 cm/step)
  double carrot_insert = 0.05;  // m, slower: a faster insert pushes the cube away
  double carrot_lift = 0.12;    // m
  double rot_step = 1.0;        // rad of hand rotation target ahead of the hand's own
  double corridor = 0.03;       // m from the pre-grasp line to count as inserting
  double at_grasp = 0.02;       // m from the grasp point to close
  double closed_angle = 0.33;   // rad, mean finger angle that counts as closed on the cube
  double rot_ok = 0.35;         // rad of rotation error allowed to insert
  double lifted_z = 0.045;      // m, cube centre above its resting 0.03
  // Read the cube's yaw from whichever of its x and y axes lies more level once the x axis is
  // clearly tipped: a cube that the reset's random steps knocked onto its side may have its x
  // axis upright, and the yaw read from it is then noise (docs/learning_results.md, session
  // 19: 0.946 of 1000 bc episodes picked, against 0.933 from the x axis alone). False: the x
  // axis always, as before session 19.
  bool yaw_from_level_axis = true;
};

class StatelessPick {
 public:
  enum Phase { kTravel, kInsert, kClose, kLift };

  explicit StatelessPick(const JacoKinematics& kinematics, const StatelessPickConfig& config = {})
      : kin_(&kinematics), c_(config) {}

  // The action for this 49-d observation; keeps no state between calls. phase: where the
  // decision fell, if wanted.
  Eigen::VectorXd Act(const Eigen::VectorXd& obs, Phase* phase = nullptr) const {
    using physics::Quat;
    using physics::Vec3;
    // ScriptedPick's gains and gears (tasks/jaco_scripted_pick.cc; kept equal on purpose)
    static constexpr double kGear[9] = {50, 100, 100, 50, 50, 50, 10, 10, 10};
    static constexpr double kKp[6] = {120, 180, 40, 12, 9, 7};
    static constexpr double kKd[6] = {10, 15, 3.0, 1.0, 0.75, 0.57};
    SB_CHECK(obs.size() == 49, "StatelessPick needs the 49-d observation, got " << obs.size());
    const Eigen::VectorXd q = obs.head(9), qd = obs.segment(16, 9);
    const Vec3 cube = obs.segment<3>(9);
    const Quat box = Quat(obs[12], obs[13], obs[14], obs[15]).normalized();
    Vec3 x = box * Vec3::UnitX();
    if (c_.yaw_from_level_axis) {
      const Vec3 y = box * Vec3::UnitY();
      // only for a clearly tipped x axis, so that an upright cube keeps the original's bits
      if (std::abs(x.z()) > 0.5 && std::abs(y.z()) < std::abs(x.z())) x = y;
    }
    const double yaw = std::remainder(std::atan2(x.y(), x.x()), M_PI / 2);
    const Quat R = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) *
                   Quat(Eigen::AngleAxisd(-c_.pitch, Vec3::UnitY())) *
                   Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
    const Vec3 grasp = cube + R * Vec3(c_.grasp_dx, c_.grasp_dy, c_.grasp_dz);
    const Vec3 pre = grasp + R * Vec3(0, 0, c_.approach_dist);
    const Vec3 hand = kin_->HandPoint(q);
    const Quat Rh = kin_->HandRotation(q);
    const double rot_err = Rh.angularDistance(R);
    const bool closed = (q[6] + q[7] + q[8]) / 3 > c_.closed_angle;
    const Vec3 axis = (grasp - pre).normalized();
    const double along = (hand - pre).dot(axis);
    const double lateral = (hand - pre - along * axis).norm();
    Vec3 target;
    Quat rot = R;
    Phase at = kTravel;
    double finger = std::nan("");  // NaN: hold the pre-shape
    if (closed && ((hand - grasp).norm() < 3 * c_.at_grasp || cube.z() > c_.lifted_z)) {
      at = kLift;
      target = Carrot(grasp, grasp + Vec3(0, 0, c_.lift_height - cube.z()), c_.carrot_lift);
      finger = c_.grip;
    } else if ((hand - grasp).norm() < c_.at_grasp) {
      at = kClose;
      target = grasp;
      finger = c_.grip;
    } else if (lateral < c_.corridor && along > -0.02 && rot_err < c_.rot_ok) {
      at = kInsert;
      target = Carrot(pre + std::max(along, 0.0) * axis, grasp, c_.carrot_insert);
    } else {
      at = kTravel;
      const double dxy = Eigen::Vector2d(hand.x() - pre.x(), hand.y() - pre.y()).norm();
      const double rise = std::min(std::max(c_.safe_height - pre.z(), 0.0),
                                   c_.funnel * dxy + c_.funnel_rot * rot_err);
      target = Carrot(hand, Vec3(pre.x(), pre.y(), pre.z() + rise), c_.carrot_travel);
      rot = Rh.slerp(rot_err > 1e-9 ? std::min(1.0, c_.rot_step / rot_err) : 1.0, R);
    }
    // IK seeded with the current joints, so the answer depends on the observation only
    Eigen::VectorXd q_des;
    kin_->SolveHandPose(target, rot, q, &q_des, 30);
    const Eigen::VectorXd tau_g = kin_->GravityTorque(q, Vec3(0, 0, -9.81));
    Eigen::VectorXd a(9);
    for (int i = 0; i < 6; ++i) {
      const double err = std::remainder(q_des[i] - q[i], 2 * M_PI);
      a[i] = std::clamp((kKp[i] * err - kKd[i] * qd[i] + tau_g[i]) / kGear[i], -1.0, 1.0);
    }
    for (int i = 6; i < 9; ++i)
      a[i] = std::isnan(finger) ? std::clamp(1.0 * (c_.preshape - q[i]) - 0.04 * qd[i], -1.0, 1.0)
                                : finger;
    if (phase != nullptr) *phase = at;
    return a;
  }

 private:
  const JacoKinematics* kin_;
  StatelessPickConfig c_;
};

}  // namespace sb::tasks
