<?xml version="1.0"?>
<!-- equidistant: planar arm, 6 revolute joints about z, total length 0.9999999999999999. Written by pdff::model::planar_arm_urdf. -->
<robot name="equidistant">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.08333333333333333 0 0" rpy="0 0 0"/>
      <mass value="0.16666666666666666"/>
      <inertia ixx="0.000008333333333333334" ixy="0" ixz="0" iyy="0.00038580246913580245" iyz="0" izz="0.00038580246913580245"/>
    </inertial>
    <visual>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.08333333333333333 0 0" rpy="0 0 0"/>
      <mass value="0.16666666666666666"/>
      <inertia ixx="0.000008333333333333334" ixy="0" ixz="0" iyy="0.00038580246913580245" iyz="0" izz="0.00038580246913580245"/>
    </inertial>
    <visual>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.16666666666666666 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.08333333333333333 0 0" rpy="0 0 0"/>
      <mass value="0.16666666666666666"/>
      <inertia ixx="0.000008333333333333334" ixy="0" ixz="0" iyy="0.00038580246913580245" iyz="0" izz="0.00038580246913580245"/>
    </inertial>
    <visual>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </collision>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.16666666666666666 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0.08333333333333333 0 0" rpy="0 0 0"/>
      <mass value="0.16666666666666666"/>
      <inertia ixx="0.000008333333333333334" ixy="0" ixz="0" iyy="0.00038580246913580245" iyz="0" izz="0.00038580246913580245"/>
    </inertial>
    <visual>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </collision>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.16666666666666666 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.08333333333333333 0 0" rpy="0 0 0"/>
      <mass value="0.16666666666666666"/>
      <inertia ixx="0.000008333333333333334" ixy="0" ixz="0" iyy="0.00038580246913580245" iyz="0" izz="0.00038580246913580245"/>
    </inertial>
    <visual>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </collision>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.16666666666666666 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0.08333333333333333 0 0" rpy="0 0 0"/>
      <mass value="0.16666666666666666"/>
      <inertia ixx="0.000008333333333333334" ixy="0" ixz="0" iyy="0.00038580246913580245" iyz="0" izz="0.00038580246913580245"/>
    </inertial>
    <visual>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.08333333333333333 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.16666666666666666"/></geometry>
    </collision>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.16666666666666666 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="tip"/>
  <joint name="tip_joint" type="fixed">
    <parent link="link6"/>
    <child link="tip"/>
    <origin xyz="0.16666666666666666 0 0" rpy="0 0 0"/>
  </joint>
</robot>
