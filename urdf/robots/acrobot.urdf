<?xml version="1.0"?>
<!--
  acrobot: a two-link acrobot (upper link 1 m, lower link 2 m, swinging in the
  x-z plane about y), written for pdff's tests in the style of Drake's files:
  its base is welded to a `world` link the file never declares, the visuals
  carry a material without a name, the joints are continuous, and no
  end-effector link marks the tip: pdff takes the far end of the lower link's
  collision cylinder. Not a copy of any file.
-->
<robot name="acrobot">
  <joint name="base_weld" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.2"/></geometry>
      <material><color rgba="0 1 0 1"/></material>
    </visual>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base_link"/>
    <child link="upper_link"/>
    <origin xyz="0 0.15 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="upper_link">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.083" ixy="0" ixz="0" iyy="0.083" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <geometry><cylinder length="1.1" radius="0.05"/></geometry>
      <material><color rgba="1 0 0 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <geometry><cylinder length="1.1" radius="0.05"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper_link"/>
    <child link="lower_link"/>
    <origin xyz="0 0.1 -1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="lower_link">
    <inertial>
      <origin xyz="0 0 -1" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.33" ixy="0" ixz="0" iyy="0.33" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -1" rpy="0 0 0"/>
      <geometry><cylinder length="2.1" radius="0.05"/></geometry>
      <material><color rgba="0 0 1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -1" rpy="0 0 0"/>
      <geometry><cylinder length="2.1" radius="0.05"/></geometry>
    </collision>
  </link>
</robot>
