<?xml version="1.0" encoding="utf-8"?>
<!-- skillbridge test robot (tests/data/robots/README.md): a 12-joint quadruped in the style of
     the common 3-joint-leg descriptions. OBJ meshes for the trunk, thighs and calves; feet are
     spheres on fixed joints with their own small mass; an imu frame on a fixed joint.
     Masses: trunk 6, hip 0.6, thigh 1.0, calf 0.2, foot 0.05 kg (total 13.4 kg). -->
<robot name="quad">
  <link name="trunk">
    <visual><geometry><mesh filename="meshes/trunk.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/trunk.obj"/></geometry></collision>
    <inertial>
      <origin xyz="0.012 0.002 -0.0005" rpy="0 0 0"/>
      <mass value="6.0"/>
      <inertia ixx="0.0158533" ixy="-3.66e-05" ixz="-6.11e-05" iyy="0.0377999" iyz="-2.75e-05" izz="0.0456542"/>
    </inertial>
  </link>
  <joint name="imu_joint" type="fixed">
    <parent link="trunk"/>
    <child link="imu_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="imu_link">
    <inertial>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="FL_hip_joint" type="revolute">
    <origin xyz="0.1805 0.047 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="FL_hip"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-0.802851455917" upper="0.802851455917"/>
  </joint>
  <link name="FL_hip">
    <collision>
      <origin xyz="0 0.08 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder length="0.04" radius="0.046"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.003 0.0008 0.0001" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000469246" ixy="-9.409e-06" ixz="-3.42e-07" iyy="0.00080749" iyz="-4.66e-07" izz="0.000552929"/>
    </inertial>
  </link>
  <joint name="FL_thigh_joint" type="revolute">
    <origin xyz="0 0.08505 0" rpy="0 0 0"/>
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-1.0471975512" upper="4.18879020479"/>
  </joint>
  <link name="FL_thigh">
    <visual><geometry><mesh filename="meshes/thigh.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/thigh.obj"/></geometry></collision>
    <inertial>
      <origin xyz="-0.003 -0.022 -0.027" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.005529065" ixy="4.825e-06" ixz="0.000343869" iyy="0.005139339" iyz="2.2448e-05" izz="0.001367788"/>
    </inertial>
  </link>
  <joint name="FL_calf_joint" type="revolute">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="FL_thigh"/>
    <child link="FL_calf"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-2.69653369433" upper="-0.916297857297"/>
  </joint>
  <link name="FL_calf">
    <visual><geometry><mesh filename="meshes/calf.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/calf.obj"/></geometry></collision>
    <inertial>
      <origin xyz="0.006 0 -0.1" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.002997972" ixy="0.0" ixz="-0.000141163" iyy="0.003014022" iyz="0.0" izz="3.2426e-05"/>
    </inertial>
  </link>
  <joint name="FL_foot_fixed" type="fixed">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="FL_calf"/>
    <child link="FL_foot"/>
  </joint>
  <link name="FL_foot">
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/>
    </inertial>
  </link>
  <joint name="FR_hip_joint" type="revolute">
    <origin xyz="0.1805 -0.047 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="FR_hip"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-0.802851455917" upper="0.802851455917"/>
  </joint>
  <link name="FR_hip">
    <collision>
      <origin xyz="0 -0.08 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder length="0.04" radius="0.046"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.003 -0.0008 0.0001" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000469246" ixy="9.409e-06" ixz="-3.42e-07" iyy="0.00080749" iyz="4.66e-07" izz="0.000552929"/>
    </inertial>
  </link>
  <joint name="FR_thigh_joint" type="revolute">
    <origin xyz="0 -0.08505 0" rpy="0 0 0"/>
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-1.0471975512" upper="4.18879020479"/>
  </joint>
  <link name="FR_thigh">
    <visual><geometry><mesh filename="meshes/thigh.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/thigh.obj"/></geometry></collision>
    <inertial>
      <origin xyz="-0.003 0.022 -0.027" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.005529065" ixy="-4.825e-06" ixz="0.000343869" iyy="0.005139339" iyz="-2.2448e-05" izz="0.001367788"/>
    </inertial>
  </link>
  <joint name="FR_calf_joint" type="revolute">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="FR_thigh"/>
    <child link="FR_calf"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-2.69653369433" upper="-0.916297857297"/>
  </joint>
  <link name="FR_calf">
    <visual><geometry><mesh filename="meshes/calf.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/calf.obj"/></geometry></collision>
    <inertial>
      <origin xyz="0.006 0 -0.1" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.002997972" ixy="0.0" ixz="-0.000141163" iyy="0.003014022" iyz="0.0" izz="3.2426e-05"/>
    </inertial>
  </link>
  <joint name="FR_foot_fixed" type="fixed">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="FR_calf"/>
    <child link="FR_foot"/>
  </joint>
  <link name="FR_foot">
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/>
    </inertial>
  </link>
  <joint name="RL_hip_joint" type="revolute">
    <origin xyz="-0.1805 0.047 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="RL_hip"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-0.802851455917" upper="0.802851455917"/>
  </joint>
  <link name="RL_hip">
    <collision>
      <origin xyz="0 0.08 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder length="0.04" radius="0.046"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.003 0.0008 0.0001" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000469246" ixy="-9.409e-06" ixz="-3.42e-07" iyy="0.00080749" iyz="-4.66e-07" izz="0.000552929"/>
    </inertial>
  </link>
  <joint name="RL_thigh_joint" type="revolute">
    <origin xyz="0 0.08505 0" rpy="0 0 0"/>
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-1.0471975512" upper="4.18879020479"/>
  </joint>
  <link name="RL_thigh">
    <visual><geometry><mesh filename="meshes/thigh.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/thigh.obj"/></geometry></collision>
    <inertial>
      <origin xyz="-0.003 -0.022 -0.027" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.005529065" ixy="4.825e-06" ixz="0.000343869" iyy="0.005139339" iyz="2.2448e-05" izz="0.001367788"/>
    </inertial>
  </link>
  <joint name="RL_calf_joint" type="revolute">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="RL_thigh"/>
    <child link="RL_calf"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-2.69653369433" upper="-0.916297857297"/>
  </joint>
  <link name="RL_calf">
    <visual><geometry><mesh filename="meshes/calf.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/calf.obj"/></geometry></collision>
    <inertial>
      <origin xyz="0.006 0 -0.1" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.002997972" ixy="0.0" ixz="-0.000141163" iyy="0.003014022" iyz="0.0" izz="3.2426e-05"/>
    </inertial>
  </link>
  <joint name="RL_foot_fixed" type="fixed">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="RL_calf"/>
    <child link="RL_foot"/>
  </joint>
  <link name="RL_foot">
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/>
    </inertial>
  </link>
  <joint name="RR_hip_joint" type="revolute">
    <origin xyz="-0.1805 -0.047 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="RR_hip"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-0.802851455917" upper="0.802851455917"/>
  </joint>
  <link name="RR_hip">
    <collision>
      <origin xyz="0 -0.08 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder length="0.04" radius="0.046"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.003 -0.0008 0.0001" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000469246" ixy="9.409e-06" ixz="-3.42e-07" iyy="0.00080749" iyz="4.66e-07" izz="0.000552929"/>
    </inertial>
  </link>
  <joint name="RR_thigh_joint" type="revolute">
    <origin xyz="0 -0.08505 0" rpy="0 0 0"/>
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-1.0471975512" upper="4.18879020479"/>
  </joint>
  <link name="RR_thigh">
    <visual><geometry><mesh filename="meshes/thigh.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/thigh.obj"/></geometry></collision>
    <inertial>
      <origin xyz="-0.003 0.022 -0.027" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.005529065" ixy="-4.825e-06" ixz="0.000343869" iyy="0.005139339" iyz="-2.2448e-05" izz="0.001367788"/>
    </inertial>
  </link>
  <joint name="RR_calf_joint" type="revolute">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="RR_thigh"/>
    <child link="RR_calf"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.01" friction="0.0"/>
    <limit effort="33.5" velocity="21" lower="-2.69653369433" upper="-0.916297857297"/>
  </joint>
  <link name="RR_calf">
    <visual><geometry><mesh filename="meshes/calf.obj"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/calf.obj"/></geometry></collision>
    <inertial>
      <origin xyz="0.006 0 -0.1" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.002997972" ixy="0.0" ixz="-0.000141163" iyy="0.003014022" iyz="0.0" izz="3.2426e-05"/>
    </inertial>
  </link>
  <joint name="RR_foot_fixed" type="fixed">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="RR_calf"/>
    <child link="RR_foot"/>
  </joint>
  <link name="RR_foot">
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/>
    </inertial>
  </link>
</robot>
