<?xml version="1.0"?>
<!-- Walker2d, skillbridge's own description, written from the numbers of the paper authors'
     walker_v2.xml (docs/physics.md, "Walker2d"). Link frames sit at their joints; masses and
     inertias are those MuJoCo computes from the capsules at density 1000. -->
<robot name="walker2d" xmlns:skillbridge="https://skillbridge.dev/urdf" skillbridge:self_collision="false">
  <material name="body"><color rgba="0.8 0.6 0.4 1"/></material>
  <material name="left"><color rgba="0.4 0.5 0.8 1"/></material>
  <link name="world"/>
  <link name="rootx_link">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="rootz_link">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <!-- the planar root chain (slide x, slide z, hinge y); URDF demands limits on a prismatic
       joint, so limited="false" switches them off -->
  <joint name="rootx" type="prismatic" skillbridge:limited="false">
    <parent link="world"/><child link="rootx_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1e9" upper="1e9" effort="0" velocity="1e9"/>
    <dynamics damping="0"/>
  </joint>
  <joint name="rootz" type="prismatic" skillbridge:limited="false">
    <parent link="rootx_link"/><child link="rootz_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1e9" upper="1e9" effort="0" velocity="1e9"/>
    <dynamics damping="0" skillbridge:ref="1.25"/>
  </joint>
  <joint name="rooty" type="continuous">
    <parent link="rootz_link"/><child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <dynamics damping="0"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.66519"/>
      <inertia ixx="0.0692459" ixy="0" ixz="0" iyy="0.0692459" iyz="0" izz="0.00445059"/>
    </inertial>
    <visual name="torso_geom" skillbridge:shape="capsule">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
      <material name="body"/>
    </visual>
    <collision name="torso_geom" skillbridge:shape="capsule">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </collision>
    <contact><lateral_friction value="0.9"/></contact>
  </link>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.225" rpy="0 0 0"/>
      <mass value="4.05789"/>
      <inertia ixx="0.0932988" ixy="0" ixz="0" iyy="0.0932988" iyz="0" izz="0.00494146"/>
    </inertial>
    <visual name="thigh_geom" skillbridge:shape="capsule">
      <origin xyz="0 0 -0.225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.45"/></geometry>
      <material name="body"/>
    </visual>
    <collision name="thigh_geom" skillbridge:shape="capsule">
      <origin xyz="0 0 -0.225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.45"/></geometry>
    </collision>
    <contact><lateral_friction value="0.9"/></contact>
  </link>
  <link name="leg">
    <inertial>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <mass value="2.78136"/>
      <inertia ixx="0.0723025" ixy="0" ixz="0" iyy="0.0723025" iyz="0" izz="0.00218219"/>
    </inertial>
    <visual name="leg_geom" skillbridge:shape="capsule">
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.5"/></geometry>
      <material name="body"/>
    </visual>
    <collision name="leg_geom" skillbridge:shape="capsule">
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.5"/></geometry>
    </collision>
    <contact><lateral_friction value="0.9"/></contact>
  </link>
  <link name="foot">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="3.16673"/>
      <inertia ixx="0.00537439" ixy="0" ixz="0" iyy="0.0239977" iyz="0" izz="0.0239977"/>
    </inertial>
    <visual name="foot_geom" skillbridge:shape="capsule">
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="body"/>
    </visual>
    <collision name="foot_geom" skillbridge:shape="capsule">
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
    <contact><lateral_friction value="0.9"/></contact>
  </link>
  <link name="foot_frame">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="thigh_joint" type="revolute">
    <parent link="torso"/><child link="thigh"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.61799387799" upper="0" effort="100" velocity="1e9"/>
    <dynamics damping="0.1" skillbridge:armature="0.01"/>
    <skillbridge:actuator gear="100" ctrl_range="-1 1"/>
  </joint>
  <joint name="leg_joint" type="revolute">
    <parent link="thigh"/><child link="leg"/>
    <origin xyz="0 0 -0.45" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.61799387799" upper="0" effort="100" velocity="1e9"/>
    <dynamics damping="0.1" skillbridge:armature="0.01"/>
    <skillbridge:actuator gear="100" ctrl_range="-1 1"/>
  </joint>
  <joint name="foot_joint" type="revolute">
    <parent link="leg"/><child link="foot"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.785398163397" upper="0.785398163397" effort="100" velocity="1e9"/>
    <dynamics damping="0.1" skillbridge:armature="0.01"/>
    <skillbridge:actuator gear="100" ctrl_range="-1 1"/>
  </joint>
  <!-- the reference's foot body frame: ground level at the zero pose (tasks.md 2.2) -->
  <joint name="foot_frame_joint" type="fixed">
    <parent link="foot"/><child link="foot_frame"/>
    <origin xyz="0.2 0 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="thigh_left">
    <inertial>
      <origin xyz="0 0 -0.225" rpy="0 0 0"/>
      <mass value="4.05789"/>
      <inertia ixx="0.0932988" ixy="0" ixz="0" iyy="0.0932988" iyz="0" izz="0.00494146"/>
    </inertial>
    <visual name="thigh_left_geom" skillbridge:shape="capsule">
      <origin xyz="0 0 -0.225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.45"/></geometry>
      <material name="left"/>
    </visual>
    <collision name="thigh_left_geom" skillbridge:shape="capsule">
      <origin xyz="0 0 -0.225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.45"/></geometry>
    </collision>
    <contact><lateral_friction value="0.9"/></contact>
  </link>
  <link name="leg_left">
    <inertial>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <mass value="2.78136"/>
      <inertia ixx="0.0723025" ixy="0" ixz="0" iyy="0.0723025" iyz="0" izz="0.00218219"/>
    </inertial>
    <visual name="leg_left_geom" skillbridge:shape="capsule">
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.5"/></geometry>
      <material name="left"/>
    </visual>
    <collision name="leg_left_geom" skillbridge:shape="capsule">
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.5"/></geometry>
    </collision>
    <contact><lateral_friction value="0.9"/></contact>
  </link>
  <link name="foot_left">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="3.16673"/>
      <inertia ixx="0.00537439" ixy="0" ixz="0" iyy="0.0239977" iyz="0" izz="0.0239977"/>
    </inertial>
    <visual name="foot_left_geom" skillbridge:shape="capsule">
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="left"/>
    </visual>
    <collision name="foot_left_geom" skillbridge:shape="capsule">
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
    <contact><lateral_friction value="1.9"/></contact>
  </link>
  <link name="foot_left_frame">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="thigh_left_joint" type="revolute">
    <parent link="torso"/><child link="thigh_left"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.61799387799" upper="0" effort="100" velocity="1e9"/>
    <dynamics damping="0.1" skillbridge:armature="0.01"/>
    <skillbridge:actuator gear="100" ctrl_range="-1 1"/>
  </joint>
  <joint name="leg_left_joint" type="revolute">
    <parent link="thigh_left"/><child link="leg_left"/>
    <origin xyz="0 0 -0.45" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.61799387799" upper="0" effort="100" velocity="1e9"/>
    <dynamics damping="0.1" skillbridge:armature="0.01"/>
    <skillbridge:actuator gear="100" ctrl_range="-1 1"/>
  </joint>
  <joint name="foot_left_joint" type="revolute">
    <parent link="leg_left"/><child link="foot_left"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.785398163397" upper="0.785398163397" effort="100" velocity="1e9"/>
    <dynamics damping="0.1" skillbridge:armature="0.01"/>
    <skillbridge:actuator gear="100" ctrl_range="-1 1"/>
  </joint>
  <!-- the reference's foot body frame: ground level at the zero pose (tasks.md 2.2) -->
  <joint name="foot_left_frame_joint" type="fixed">
    <parent link="foot_left"/><child link="foot_left_frame"/>
    <origin xyz="0.2 0 -0.1" rpy="0 0 0"/>
  </joint>
</robot>
