#pragma once
// Kinematics of the Jaco arm from its RobotModel alone (no simulation state touched): forward
// kinematics of every link, the hand point of tasks.md 6, gravity torques, and a damped
// least-squares inverse kinematics for a hand pose. Used by the scripted controllers.
#include <vector>

#include <Eigen/Core>

#include "physics/robot_model.h"
#include "physics/types.h"

namespace sb::tasks {

class JacoKinematics {
 public:
  explicit JacoKinematics(const physics::RobotModel& model);

  // X_WL of every link at joint positions q (nq x 1), base at the world origin.
  std::vector<physics::Pose> LinkPoses(const Eigen::VectorXd& q) const;
  // The reference's hand_pos: the mean of the four hand_point_* frames (tasks.md 6).
  physics::Vec3 HandPoint(const Eigen::VectorXd& q) const;
  // Orientation of jaco_link_hand in W.
  physics::Quat HandRotation(const Eigen::VectorXd& q) const;
  // Joint torques (nq x 1, N*m) that balance gravity g_W at q.
  Eigen::VectorXd GravityTorque(const Eigen::VectorXd& q, const physics::Vec3& g_W) const;

  // Arm joints (the first six) that put the hand point at p_W with the hand rotation R_W,
  // starting from q_seed; the fingers keep their seed values. Returns the position error (m)
  // plus 0.1 m per rad of rotation error reached after `iterations` damped Gauss-Newton steps.
  double SolveHandPose(const physics::Vec3& p_W, const physics::Quat& R_W,
                       const Eigen::VectorXd& q_seed, Eigen::VectorXd* q_out,
                       int iterations = 100) const;

  int hand_link() const { return hand_link_; }

 private:
  int ParentLink(int link) const;
  // X_PC of link i (its joint's frame times the joint's motion at q), as LinkPoses composes it.
  physics::Pose LocalPose(int link, const Eigen::VectorXd& q) const;
  // The same for a link on a moving joint, at joint position `angle`.
  physics::Pose JointPose(int link, double angle) const;

  const physics::RobotModel* model_;
  int hand_link_ = -1;
  std::vector<int> hand_point_links_;
  std::vector<int> joint_dof_;  // per joint: index into q, or -1 for fixed
  // The IK reads only the hand and hand-point links: those and their ancestors, ascending (so in
  // topological order), and per arm joint k the first position in it whose pose depends on
  // q[k]. Its finite differences recompute the chain from there, with the same operations in
  // the same order as LinkPoses, so the solution keeps its bits. Of the hand points (leaves) it
  // computes only the position, which is the same expression as the pose's.
  std::vector<int> ik_links_;
  std::vector<bool> ik_point_;  // per link: one of the hand points
  std::vector<size_t> ik_first_moved_;
};

}  // namespace sb::tasks
