<?xml version="1.0"?>
<!-- skillbridge test robot (tests/data/robots/README.md): a 9-joint humanoid made of capsules in
     Bullet's URDF dialect (<capsule radius length>, as Bullet's humanoid samples), plus one visual
     in skillbridge's own capsule form. Pelvis root with mass: a floating base.
     Masses: pelvis 8, torso 12, head 3, upper arms 1.5, forearms 1, thighs 5, shins 3, feet 1 kg
     (total 46 kg). -->
<robot name="humanoid" xmlns:skillbridge="https://skillbridge.dev/urdf">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><capsule radius="0.09" length="0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><capsule radius="0.09" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="abdomen_y" type="revolute">
    <parent link="pelvis"/>
    <child link="torso"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.7854" upper="0.5236" effort="100" velocity="10"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.2"/>
      <mass value="12"/>
      <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.18" iyz="0" izz="0.05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><capsule radius="0.11" length="0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><capsule radius="0.11" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="neck" type="fixed">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0 0 0.45"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.1"/>
      <mass value="3"/>
      <inertia ixx="0.0109" ixy="0" ixz="0" iyy="0.0109" iyz="0" izz="0.0109"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><sphere radius="0.095"/></geometry>
    </collision>
  </link>
  <joint name="left_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="left_upper_arm"/>
    <origin xyz="0 0.17 0.38"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="3.1416" effort="100" velocity="10"/>
  </joint>
  <link name="left_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.14"/>
      <mass value="1.5"/>
      <inertia ixx="0.011" ixy="0" ixz="0" iyy="0.011" iyz="0" izz="0.0012"/>
    </inertial>
    <visual skillbridge:shape="capsule">
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><capsule radius="0.04" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="left_elbow" type="revolute">
    <parent link="left_upper_arm"/>
    <child link="left_forearm"/>
    <origin xyz="0 0 -0.28"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.618" upper="0" effort="100" velocity="10"/>
  </joint>
  <link name="left_forearm">
    <inertial>
      <origin xyz="0 0 -0.13"/>
      <mass value="1.0"/>
      <inertia ixx="0.0065" ixy="0" ixz="0" iyy="0.0065" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><capsule radius="0.035" length="0.19"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><capsule radius="0.035" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="right_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="right_upper_arm"/>
    <origin xyz="0 -0.17 0.38"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="3.1416" effort="100" velocity="10"/>
  </joint>
  <link name="right_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.14"/>
      <mass value="1.5"/>
      <inertia ixx="0.011" ixy="0" ixz="0" iyy="0.011" iyz="0" izz="0.0012"/>
    </inertial>
    <visual skillbridge:shape="capsule">
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><capsule radius="0.04" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="right_elbow" type="revolute">
    <parent link="right_upper_arm"/>
    <child link="right_forearm"/>
    <origin xyz="0 0 -0.28"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.618" upper="0" effort="100" velocity="10"/>
  </joint>
  <link name="right_forearm">
    <inertial>
      <origin xyz="0 0 -0.13"/>
      <mass value="1.0"/>
      <inertia ixx="0.0065" ixy="0" ixz="0" iyy="0.0065" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><capsule radius="0.035" length="0.19"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><capsule radius="0.035" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="left_hip" type="revolute">
    <parent link="pelvis"/>
    <child link="left_thigh"/>
    <origin xyz="0 0.09 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="0.5236" effort="100" velocity="10"/>
  </joint>
  <link name="left_thigh">
    <inertial>
      <origin xyz="0 0 -0.2"/>
      <mass value="5"/>
      <inertia ixx="0.09" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.008"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><capsule radius="0.06" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><capsule radius="0.06" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="left_knee" type="revolute">
    <parent link="left_thigh"/>
    <child link="left_shin"/>
    <origin xyz="0 0 -0.42"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.618" effort="100" velocity="10"/>
  </joint>
  <link name="left_shin">
    <inertial>
      <origin xyz="0 0 -0.19"/>
      <mass value="3"/>
      <inertia ixx="0.045" ixy="0" ixz="0" iyy="0.045" iyz="0" izz="0.0035"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <geometry><capsule radius="0.045" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <geometry><capsule radius="0.045" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="left_ankle" type="fixed">
    <parent link="left_shin"/>
    <child link="left_foot"/>
    <origin xyz="0 0 -0.42"/>
  </joint>
  <link name="left_foot">
    <inertial>
      <origin xyz="0 0 -0.03"/>
      <mass value="1"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 1.5707963 0"/>
      <geometry><capsule radius="0.03" length="0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 1.5707963 0"/>
      <geometry><capsule radius="0.03" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="right_hip" type="revolute">
    <parent link="pelvis"/>
    <child link="right_thigh"/>
    <origin xyz="0 -0.09 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="0.5236" effort="100" velocity="10"/>
  </joint>
  <link name="right_thigh">
    <inertial>
      <origin xyz="0 0 -0.2"/>
      <mass value="5"/>
      <inertia ixx="0.09" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.008"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><capsule radius="0.06" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><capsule radius="0.06" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="right_knee" type="revolute">
    <parent link="right_thigh"/>
    <child link="right_shin"/>
    <origin xyz="0 0 -0.42"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.618" effort="100" velocity="10"/>
  </joint>
  <link name="right_shin">
    <inertial>
      <origin xyz="0 0 -0.19"/>
      <mass value="3"/>
      <inertia ixx="0.045" ixy="0" ixz="0" iyy="0.045" iyz="0" izz="0.0035"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <geometry><capsule radius="0.045" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <geometry><capsule radius="0.045" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="right_ankle" type="fixed">
    <parent link="right_shin"/>
    <child link="right_foot"/>
    <origin xyz="0 0 -0.42"/>
  </joint>
  <link name="right_foot">
    <inertial>
      <origin xyz="0 0 -0.03"/>
      <mass value="1"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 1.5707963 0"/>
      <geometry><capsule radius="0.03" length="0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 1.5707963 0"/>
      <geometry><capsule radius="0.03" length="0.14"/></geometry>
    </collision>
  </link>
</robot>
