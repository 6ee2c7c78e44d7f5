<?xml version="1.0"?>
<!-- fuzz seed: the dialects (massless root, frames without <inertial>, Bullet's capsule, a mesh,
     file://, mimic, joint friction) -->
<robot name="dialects">
  <link name="base"/>
  <link name="body">
    <inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0.01" iyy="0.1" iyz="0" izz="0.05"/></inertial>
    <visual><geometry><mesh filename="file://meshes/calf.obj" scale="1 1 -1"/></geometry></visual>
    <collision><geometry><capsule radius="0.05" length="0.3"/></geometry></collision>
    <collision><origin xyz="0 0 0.2"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
    <collision><origin xyz="0 0 -0.2"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="yaw" type="continuous">
    <parent link="base"/><child link="body"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.05" friction="0.1"/>
  </joint>
  <link name="finger">
    <inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-5"/></inertial>
    <collision><geometry><mesh filename="meshes/thigh.obj"/></geometry></collision>
  </link>
  <joint name="grip" type="revolute">
    <parent link="body"/><child link="finger"/>
    <origin xyz="0.1 0 0" rpy="0 1.5707963 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" effort="5" velocity="2"/>
    <mimic joint="yaw" multiplier="1" offset="0"/>
  </joint>
  <link name="tool_frame"/>
  <joint name="tool" type="fixed">
    <parent link="finger"/><child link="tool_frame"/>
    <origin xyz="0 0 0.05"/>
  </joint>
</robot>
