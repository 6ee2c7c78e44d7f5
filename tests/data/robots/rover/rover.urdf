<?xml version="1.0"?>
<!-- skillbridge test robot (tests/data/robots/README.md): a differential-drive base in the style
     of ROS mobile robots. The chassis is the root and has mass, so the base floats; the sensor
     frames (imu, laser, camera and its optical frame) are links without <inertial> on fixed joints.
     Chassis 0.5 x 0.4 x 0.2 m box of 20 kg; wheels solid cylinders r 0.1, length 0.05, 2 kg;
     a 0.5 kg caster sphere of radius 0.05. -->
<robot name="rover">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="20"/>
      <!-- m/12 (b^2 + c^2), m/12 (a^2 + c^2), m/12 (a^2 + b^2) -->
      <inertia ixx="0.333333333" ixy="0" ixz="0" iyy="0.483333333" iyz="0" izz="0.683333333"/>
    </inertial>
    <visual><geometry><box size="0.5 0.4 0.2"/></geometry></visual>
    <collision><geometry><box size="0.5 0.4 0.2"/></geometry></collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0.1 0.225 -0.05" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.01"/>
  </joint>
  <link name="left_wheel">
    <inertial>
      <mass value="2"/>
      <!-- m (3 r^2 + h^2) / 12 about x and y, m r^2 / 2 about the axle z -->
      <inertia ixx="0.0054166667" ixy="0" ixz="0" iyy="0.0054166667" iyz="0" izz="0.01"/>
    </inertial>
    <visual><geometry><cylinder radius="0.1" length="0.05"/></geometry></visual>
    <collision><geometry><cylinder radius="0.1" length="0.05"/></geometry></collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0.1 -0.225 -0.05" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.01"/>
  </joint>
  <link name="right_wheel">
    <inertial>
      <mass value="2"/>
      <inertia ixx="0.0054166667" ixy="0" ixz="0" iyy="0.0054166667" iyz="0" izz="0.01"/>
    </inertial>
    <visual><geometry><cylinder radius="0.1" length="0.05"/></geometry></visual>
    <collision><geometry><cylinder radius="0.1" length="0.05"/></geometry></collision>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster"/>
    <origin xyz="-0.2 0 -0.1"/>
  </joint>
  <link name="caster">
    <inertial>
      <mass value="0.5"/>
      <!-- 2/5 m r^2 -->
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="imu_joint" type="fixed">
    <parent link="base_link"/>
    <child link="imu_link"/>
    <origin xyz="0 0 0.02"/>
  </joint>
  <link name="imu_link"/>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser_frame"/>
    <origin xyz="0.2 0 0.15"/>
  </joint>
  <link name="laser_frame">
    <visual><geometry><cylinder radius="0.03" length="0.05"/></geometry></visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="base_link"/>
    <child link="camera_link"/>
    <origin xyz="0.25 0 0.05"/>
  </joint>
  <link name="camera_link"/>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/>
    <child link="camera_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>
  <link name="camera_optical_frame"/>
  <gazebo reference="left_wheel"><mu1>1.0</mu1><mu2>1.0</mu2></gazebo>
</robot>
