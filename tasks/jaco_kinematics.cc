#include "tasks/jaco_kinematics.h"

#include <cmath>

#include <Eigen/Dense>

#include "common/error.h"

namespace sb::tasks {

using physics::Pose;
using physics::Quat;
using physics::Vec3;

JacoKinematics::JacoKinematics(const physics::RobotModel& model) : model_(&model) {
  hand_link_ = model.LinkIndex("jaco_link_hand");
  if (hand_link_ < 0) throw InputError(model.source_path + ": no link 'jaco_link_hand'");
  for (const char* name :
       {"hand_point_hand", "hand_point_finger_1", "hand_point_finger_2", "hand_point_finger_3"}) {
    const int link = model.LinkIndex(name);
    if (link < 0) throw InputError(model.source_path + ": no link '" + std::string(name) + "'");
    hand_point_links_.push_back(link);
  }
  joint_dof_.assign(model.joints.size(), -1);
  for (size_t d = 0; d < model.dof_joints.size(); ++d) joint_dof_[model.dof_joints[d]] = d;

  std::vector<bool> needed(model.links.size(), false);
  std::vector<int> ends = hand_point_links_;
  ends.push_back(hand_link_);
  for (int link : ends)
    for (int l = link; l > 0 && !needed[l]; l = ParentLink(l)) needed[l] = true;
  for (size_t i = 1; i < model.links.size(); ++i)
    if (needed[i]) ik_links_.push_back(static_cast<int>(i));
  ik_point_.assign(model.links.size(), false);
  for (int link : hand_point_links_) ik_point_[link] = true;
  constexpr int kArm = 6;
  ik_first_moved_.assign(kArm, ik_links_.size());
  for (size_t pos = 0; pos < ik_links_.size(); ++pos) {
    const int dof = joint_dof_[model.links[ik_links_[pos]].parent_joint];
    if (dof >= 0 && dof < kArm && ik_first_moved_[dof] == ik_links_.size())
      ik_first_moved_[dof] = pos;
  }
}

int JacoKinematics::ParentLink(int link) const {
  return model_->joints[model_->links[link].parent_joint].parent_link;
}

Pose JacoKinematics::LocalPose(int link, const Eigen::VectorXd& q) const {
  const int j = model_->links[link].parent_joint;
  return joint_dof_[j] < 0 ? model_->joints[j].X_PJ : JointPose(link, q[joint_dof_[j]]);
}

Pose JacoKinematics::JointPose(int link, double angle) const {
  const physics::JointSpec& joint = model_->joints[model_->links[link].parent_joint];
  SB_CHECK(joint.type != physics::JointType::kPrismatic, "prismatic joints not supported");
  return joint.X_PJ * Pose{Vec3::Zero(), Quat(Eigen::AngleAxisd(angle, joint.axis_J))};
}

std::vector<Pose> JacoKinematics::LinkPoses(const Eigen::VectorXd& q) const {
  const physics::RobotModel& m = *model_;
  SB_CHECK(q.size() == m.nq(), "LinkPoses: q has " << q.size() << " values, expected " << m.nq());
  std::vector<Pose> X(m.links.size());
  for (size_t i = 1; i < m.links.size(); ++i)  // links are in topological order
    X[i] = X[ParentLink(static_cast<int>(i))] * LocalPose(static_cast<int>(i), q);
  return X;
}

Vec3 JacoKinematics::HandPoint(const Eigen::VectorXd& q) const {
  const std::vector<Pose> X = LinkPoses(q);
  Vec3 p = Vec3::Zero();
  for (int link : hand_point_links_) p += X[link].p / 4.0;
  return p;
}

Quat JacoKinematics::HandRotation(const Eigen::VectorXd& q) const {
  return LinkPoses(q)[hand_link_].q;
}

Eigen::VectorXd JacoKinematics::GravityTorque(const Eigen::VectorXd& q, const Vec3& g_W) const {
  const physics::RobotModel& m = *model_;
  const std::vector<Pose> X = LinkPoses(q);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nq());
  // each link's weight acts at its COM on every moving joint between it and the root
  for (size_t i = 1; i < m.links.size(); ++i) {
    const double mass = m.links[i].mass;
    if (mass <= 0) continue;
    const Vec3 p_com = X[i] * m.links[i].X_LI.p;
    const Vec3 f = mass * g_W;
    for (int l = static_cast<int>(i); l > 0;) {
      const int j = m.links[l].parent_joint;
      const physics::JointSpec& joint = m.joints[j];
      if (joint_dof_[j] >= 0) {
        const Pose X_WJ = X[joint.parent_link] * joint.X_PJ;
        const Vec3 axis_W = X_WJ.q * joint.axis_J;
        tau[joint_dof_[j]] -= axis_W.dot((p_com - X_WJ.p).cross(f));
      }
      l = joint.parent_link;
    }
  }
  return tau;
}

double JacoKinematics::SolveHandPose(const Vec3& p_W, const Quat& R_W,
                                     const Eigen::VectorXd& q_seed, Eigen::VectorXd* q_out,
                                     int iterations) const {
  constexpr int kArm = 6;
  constexpr double kRotWeight = 0.1;  // m per rad
  constexpr double kStep = 1e-6;      // rad, finite differences
  const physics::RobotModel& m = *model_;
  SB_CHECK(q_seed.size() == m.nq(),
           "SolveHandPose: q has " << q_seed.size() << " values, expected " << m.nq());
  // X and X_PC at q for the IK's links; Xk the same chain with one arm joint moved
  std::vector<Pose> X(m.links.size()), X_PC(m.links.size()), Xk(m.links.size());
  auto residual_of = [&](const std::vector<Pose>& XX) {
    Vec3 p = Vec3::Zero();
    for (int link : hand_point_links_) p += XX[link].p / 4.0;
    const Eigen::AngleAxisd err(R_W * XX[hand_link_].q.conjugate());
    Eigen::Matrix<double, 6, 1> r;
    r.head<3>() = p_W - p;
    r.tail<3>() = kRotWeight * err.angle() * err.axis();
    return r;
  };
  auto residual_at = [&](const Eigen::VectorXd& qq) {
    for (int link : ik_links_) {
      X_PC[link] = LocalPose(link, qq);
      if (ik_point_[link])
        X[link].p = X[ParentLink(link)] * X_PC[link].p;
      else
        X[link] = X[ParentLink(link)] * X_PC[link];
    }
    return residual_of(X);
  };
  Eigen::VectorXd q = q_seed;
  Eigen::Matrix<double, 6, 1> r = residual_at(q);
  for (int it = 0; it < iterations && r.norm() > 1e-9; ++it) {
    Eigen::Matrix<double, 6, kArm> J;
    Xk = X;
    for (int k = 0; k < kArm; ++k) {
      const double moved = q[k] + kStep;  // no copy of q: one allocation less per difference
      const size_t first = ik_first_moved_[k];
      for (size_t pos = first; pos < ik_links_.size(); ++pos) {
        const int link = ik_links_[pos];
        if (pos == first)
          Xk[link] = Xk[ParentLink(link)] * JointPose(link, moved);
        else if (ik_point_[link])
          Xk[link].p = Xk[ParentLink(link)] * X_PC[link].p;
        else
          Xk[link] = Xk[ParentLink(link)] * X_PC[link];
      }
      J.col(k) = (r - residual_of(Xk)) / kStep;  // d(achieved)/dq
      for (size_t pos = first; pos < ik_links_.size(); ++pos)
        Xk[ik_links_[pos]] = X[ik_links_[pos]];
    }
    const double lambda = 1e-4;
    const Eigen::Matrix<double, kArm, 1> dq =
        (J.transpose() * J + lambda * Eigen::Matrix<double, kArm, kArm>::Identity())
            .ldlt()
            .solve(J.transpose() * r);
    const double scale = std::min(1.0, 0.5 / dq.cwiseAbs().maxCoeff());
    q.head(kArm) += scale * dq;
    r = residual_at(q);
  }
  *q_out = q;
  return r.head<3>().norm() + r.tail<3>().norm();
}

}  // namespace sb::tasks
