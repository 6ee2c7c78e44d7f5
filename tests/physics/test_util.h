#pragma once
// Shared helpers for physics tests: paths and tiny URDFs as string literals.
#include <string>

#include "physics/robot_model.h"
#include "physics/urdf_loader.h"

namespace sb::physics::testing {

inline std::string RepoPath(const std::string& relative) {
  return std::string(SB_SOURCE_DIR) + "/" + relative;
}

inline RobotModel LoadWalker() { return LoadUrdfFile(RepoPath("robots/walker2d/walker2d.urdf")); }

// A 1 m pendulum: a 1 kg point-like sphere on a massless-looking rod, hinge about y at the origin.
inline const char* kPendulumUrdf = R"(<?xml version="1.0"?>
<robot name="pendulum" xmlns:skillbridge="https://skillbridge.dev/urdf">
  <link name="world"/>
  <link name="bob">
    <inertial><origin xyz="0 0 -1"/><mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 -1"/><geometry><sphere radius="0.05"/></geometry></visual>
  </link>
  <joint name="hinge" type="continuous">
    <parent link="world"/><child link="bob"/>
    <origin xyz="0 0 2"/><axis xyz="0 1 0"/>
    <skillbridge:actuator gear="10" ctrl_range="-1 1"/>
  </joint>
</robot>)";

// A limited hinge for limit tests.
inline const char* kLimitedArmUrdf = R"(<?xml version="1.0"?>
<robot name="arm" xmlns:skillbridge="https://skillbridge.dev/urdf">
  <link name="world"/>
  <link name="arm">
    <inertial><origin xyz="0.25 0 0"/><mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="world"/><child link="arm"/>
    <origin xyz="0 0 1"/><axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="10"/>
    <dynamics damping="0.1" skillbridge:armature="0.01"/>
    <skillbridge:actuator gear="5" ctrl_range="-1 1"/>
  </joint>
</robot>)";

}  // namespace sb::physics::testing
