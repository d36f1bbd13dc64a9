<?xml version="1.0"?>
<!--
  pendulum: one 1 m rod of 1 kg hanging along -z and swinging about y, for
  checking pdff's physics against the closed-form pendulum (written for
  pdff's tests, not a copy of any file). About the pivot the rod's moment of
  inertia is 1/12 + 1 x 0.5^2 = 1/3 kg m^2, so its small-angle period is
  2 pi sqrt(I / (m g d)) = 1.6379 s at g = 9.81 m/s^2.
-->
<robot name="pendulum">
  <link name="base"/>
  <joint name="pivot" type="continuous">
    <parent link="base"/>
    <child link="rod"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="rod">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0833333333333" ixy="0" ixz="0" iyy="0.0833333333333" iyz="0" izz="0.0001"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="1"/></geometry>
    </collision>
  </link>
  <joint name="bob_joint" type="fixed">
    <parent link="rod"/>
    <child link="bob"/>
    <origin xyz="0 0 -1" rpy="0 0 0"/>
  </joint>
  <link name="bob"/>
</robot>
