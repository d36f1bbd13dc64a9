<?xml version="1.0"?>
<!--
  double_pendulum: two 0.5 m links hanging along -z and swinging about y,
  written for pdff's tests: the first joint is continuous without any
  <limit>, the second revolute with a <limit> that gives effort and velocity
  but no lower/upper (which urdf-rs reads as 0/0). pdff treats both as
  unlimited and says so. Not a copy of any file.
-->
<robot name="double_pendulum">
  <link name="base"/>
  <joint name="pivot" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0104" ixy="0" ixz="0" iyy="0.0104" iyz="0" izz="0.0001"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.5"/></geometry>
    </collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="upper"/>
    <child link="lower"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="5" velocity="10"/>
  </joint>
  <link name="lower">
    <inertial>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0104" ixy="0" ixz="0" iyy="0.0104" iyz="0" izz="0.0001"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.5"/></geometry>
    </collision>
  </link>
  <joint name="bob_joint" type="fixed">
    <parent link="lower"/>
    <child link="bob"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
  </joint>
  <link name="bob"/>
</robot>
