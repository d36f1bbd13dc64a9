<?xml version="1.0"?>
<!--
  iiwa_like: a seven-joint arm with the published kinematics of a KUKA LBR
  iiwa 14 (joint 2 to joint 4: 0.42 m, joint 4 to joint 6: 0.40 m, joint 7
  and the flange 0.081 m beyond joint 6), straight up at zero, with the
  fixed *_offset joint and tiny *_jointbody link that MuJoCo-Menagerie
  conversions write after every joint. Masses and inertias are plausible, not the vendor's.
  Written for pdff's tests: joints 2, 4 and 6 move in a vertical plane.
-->
<robot name="iiwa_like">
  <link name="world"/>
  <link name="base"/>
  <joint name="base_fixed" type="fixed"><parent link="world"/><child link="base"/></joint>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="link1_jointbody"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967" upper="2.967" effort="320" velocity="1.5"/>
  </joint>
  <link name="link1_jointbody"><inertial><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial></link>
  <joint name="link1_offset" type="fixed"><parent link="link1_jointbody"/><child link="link1"/></joint>
  <link name="link1">
    <inertial><origin xyz="0 0 0.12"/><mass value="4.0"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.02"/></inertial>
    <visual><origin xyz="0 0 0.12"/><geometry><cylinder radius="0.06" length="0.240"/></geometry></visual>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2_jointbody"/>
    <origin xyz="0 0 0.2025" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0943" upper="2.0943" effort="320" velocity="1.5"/>
  </joint>
  <link name="link2_jointbody"><inertial><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial></link>
  <joint name="link2_offset" type="fixed"><parent link="link2_jointbody"/><child link="link2"/></joint>
  <link name="link2">
    <inertial><origin xyz="0 0 0.21"/><mass value="4.0"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.018" iyz="0" izz="0.044"/></inertial>
    <visual><origin xyz="0 0 0.21"/><geometry><cylinder radius="0.06" length="0.420"/></geometry></visual>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3_jointbody"/>
    <origin xyz="0 0 0.2045" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967" upper="2.967" effort="176" velocity="1.5"/>
  </joint>
  <link name="link3_jointbody"><inertial><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial></link>
  <joint name="link3_offset" type="fixed"><parent link="link3_jointbody"/><child link="link3"/></joint>
  <link name="link3">
    <inertial><origin xyz="0 0 0.12"/><mass value="3.0"/><inertia ixx="0.08" ixy="0" ixz="0" iyy="0.075" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0 0 0.12"/><geometry><cylinder radius="0.06" length="0.240"/></geometry></visual>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4_jointbody"/>
    <origin xyz="0 0 0.2155" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.0943" upper="2.0943" effort="176" velocity="1.5"/>
  </joint>
  <link name="link4_jointbody"><inertial><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial></link>
  <joint name="link4_offset" type="fixed"><parent link="link4_jointbody"/><child link="link4"/></joint>
  <link name="link4">
    <inertial><origin xyz="0 0 0.13"/><mass value="2.7"/><inertia ixx="0.03" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.029"/></inertial>
    <visual><origin xyz="0 0 0.13"/><geometry><cylinder radius="0.06" length="0.260"/></geometry></visual>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/><child link="link5_jointbody"/>
    <origin xyz="0 0 0.1845" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967" upper="2.967" effort="110" velocity="1.5"/>
  </joint>
  <link name="link5_jointbody"><inertial><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial></link>
  <joint name="link5_offset" type="fixed"><parent link="link5_jointbody"/><child link="link5"/></joint>
  <link name="link5">
    <inertial><origin xyz="0 0 0.11"/><mass value="1.7"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.018" iyz="0" izz="0.005"/></inertial>
    <visual><origin xyz="0 0 0.11"/><geometry><cylinder radius="0.06" length="0.220"/></geometry></visual>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/><child link="link6_jointbody"/>
    <origin xyz="0 0 0.2155" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0943" upper="2.0943" effort="40" velocity="1.5"/>
  </joint>
  <link name="link6_jointbody"><inertial><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial></link>
  <joint name="link6_offset" type="fixed"><parent link="link6_jointbody"/><child link="link6"/></joint>
  <link name="link6">
    <inertial><origin xyz="0 0 0.0"/><mass value="1.8"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.0036" iyz="0" izz="0.0047"/></inertial>
    <visual><origin xyz="0 0 0.0"/><geometry><cylinder radius="0.06" length="0.050"/></geometry></visual>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6"/><child link="link7_jointbody"/>
    <origin xyz="0 0 0.081" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967" upper="2.967" effort="40" velocity="1.5"/>
  </joint>
  <link name="link7_jointbody"><inertial><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial></link>
  <joint name="link7_offset" type="fixed"><parent link="link7_jointbody"/><child link="link7"/></joint>
  <link name="link7">
    <inertial><origin xyz="0 0 0.02"/><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 0.02"/><geometry><cylinder radius="0.06" length="0.050"/></geometry></visual>
  </link>
  <joint name="flange_fixed" type="fixed"><parent link="link7"/><child link="flange"/><origin xyz="0 0 0"/></joint>
  <link name="flange"/>
</robot>
