#pragma once
// RobotModel: a robot as plain data, as read from URDF, before any Bullet object exists.
// Links are in topological order (parent before child); link 0 is the root.
#include <optional>
#include <string>
#include <vector>

#include "physics/types.h"

namespace sb::physics {

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };
// URDF's name of the type: "fixed", "revolute", "continuous", "prismatic".
const char* JointTypeName(JointType type);

struct LinkSpec {
  std::string name;
  int parent_joint = -1;             // index into RobotModel::joints; -1 for the root
  double mass = 0.0;                 // kg; 0 for massless frames (mass 0, or no <inertial>)
  Pose X_LI;                         // inertial frame I in link frame L (centre of mass + axes)
  Vec3 inertia_diag = Vec3::Zero();  // principal moments about the COM, in I (kg*m^2)
  std::vector<Shape> visuals;        // shapes in link frame L
  std::vector<Shape> collisions;     // shapes in link frame L
  Surface surface;
};

struct ActuatorSpec {
  double gear = 1.0;  // torque (N*m) or force (N) per unit control
  double ctrl_min = -1.0;
  double ctrl_max = 1.0;
};

struct JointSpec {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Pose X_PJ;                    // joint frame J in parent link frame P (URDF <origin>)
  Vec3 axis_J = Vec3::UnitX();  // unit axis in J (= child frame at q = 0)
  bool limited = false;
  double lower = 0.0, upper = 0.0;  // rad | m
  double damping = 0.0;             // N*m*s/rad | N*s/m, applied by the layer each substep
  double armature = 0.0;            // kg*m^2 | kg, reflected rotor inertia (docs/physics.md)
  double ref = 0.0;                 // default position (MuJoCo's ref / qpos0), rad | m
  std::optional<ActuatorSpec> actuator;
};

struct RobotModel {
  std::string name;
  std::string source_path;  // file it was read from, for error messages
  // The root is welded to the world: a root named "world", a massless root (PyBullet's rule), or
  // an explicit option (docs/physics.md, "URDF dialects").
  bool fixed_base = true;
  bool self_collision = false;
  std::vector<LinkSpec> links;
  std::vector<JointSpec> joints;  // every URDF joint, fixed ones included, in URDF order
  // Moving joints (not kFixed) in the order their coordinates appear in qpos/qvel.
  std::vector<int> dof_joints;
  // Actuated joints in actuator order (the URDF order of <skillbridge:actuator> elements).
  std::vector<int> actuator_joints;
  // What the loader read but does not simulate, or decided by a rule rather than the file, one
  // sentence each ("file:line: joint 'j': ...").
  std::vector<std::string> warnings;

  int nq() const { return static_cast<int>(dof_joints.size()); }
  int nv() const { return nq(); }
  int nu() const { return static_cast<int>(actuator_joints.size()); }
  int LinkIndex(const std::string& link_name) const;    // -1 if absent
  int JointIndex(const std::string& joint_name) const;  // -1 if absent
  double TotalMass() const;
};

}  // namespace sb::physics
