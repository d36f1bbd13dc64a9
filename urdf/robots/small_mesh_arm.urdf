<?xml version="1.0"?>
<!--
  small_mesh_arm: a 0.2 m 2-DOF planar arm (links 0.12 and 0.08 m) whose
  visuals are meshes named by package:// URIs that do not exist, written for
  pdff's tests: pdff never reads meshes nor calls ROS tools, and a 0.2 m arm
  learns as well as a 1 m one (the reach cost is relative to the arm's
  reach). Not a copy of any file.
-->
<robot name="small_mesh_arm">
  <link name="base">
    <visual>
      <geometry><mesh filename="package://small_mesh_arm/meshes/base.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="1.5" velocity="6"/>
  </joint>
  <link name="arm">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://small_mesh_arm/meshes/arm.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="arm"/>
    <child link="forearm"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="1.0" velocity="6"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.04 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00003" iyz="0" izz="0.00003"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://small_mesh_arm/meshes/forearm.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0.08 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
