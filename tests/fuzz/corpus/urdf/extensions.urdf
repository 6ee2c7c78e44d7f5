<?xml version="1.0"?>
<!-- fuzz seed: every skillbridge extension once -->
<robot name="ext" xmlns:skillbridge="https://skillbridge.dev/urdf" skillbridge:self_collision="true" skillbridge:fixed_base="true">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="world"/>
  <link name="slider">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="slide" type="prismatic" skillbridge:limited="false">
    <parent link="world"/><child link="slider"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1e9" upper="1e9" effort="0" velocity="1e9"/>
    <dynamics damping="0" skillbridge:ref="0.5"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0 0 -0.5" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.02" ixy="0.0001" ixz="0" iyy="0.02" iyz="0" izz="0.001"/></inertial>
    <visual skillbridge:shape="capsule"><origin xyz="0 0 -0.5"/><geometry><cylinder radius="0.05" length="1"/></geometry><material name="red"/></visual>
    <collision skillbridge:shape="capsule"><origin xyz="0 0 -0.5"/><geometry><cylinder radius="0.05" length="1"/></geometry></collision>
    <contact><lateral_friction value="1.9"/><rolling_friction value="0.01"/><spinning_friction value="0.01"/><restitution value="0.1"/><stiffness value="1000"/><damping value="10"/><friction_anchor/></contact>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="slider"/><child link="arm"/>
    <origin xyz="0 0 2" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="10"/>
    <dynamics damping="0.1" skillbridge:armature="0.01"/>
    <skillbridge:actuator gear="100" ctrl_range="-1 1"/>
  </joint>
</robot>
