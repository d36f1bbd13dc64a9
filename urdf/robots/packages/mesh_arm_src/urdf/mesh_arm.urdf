<?xml version="1.0"?>
<!--
  mesh_arm: a three-link planar arm on a table (axes about z) whose links
  carry only meshes, named package://mesh_arm_description/meshes/..., as
  SolidWorks exports write them: a binary STL, an ASCII STL and an OBJ box
  of 0.40, 0.30 and 0.12 m along each link. No end-effector link: the tip
  is the far end of the hand's mesh. Written for pdff's tests.
-->
<robot name="mesh_arm">
  <material name=""><color rgba="0.7 0.7 0.7 1"/></material>
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="20" velocity="5"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.2 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0054" iyz="0" izz="0.0054"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://mesh_arm_description/meshes/upper_arm.stl"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://mesh_arm_description/meshes/upper_arm.stl"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="10" velocity="5"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.15 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0023" iyz="0" izz="0.0023"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://mesh_arm_description/meshes/forearm.stl"/></geometry>
    </visual>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="forearm"/>
    <child link="hand"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="5" velocity="5"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0.06 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00012" iyz="0" izz="0.00012"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://mesh_arm_description/meshes/hand.obj"/></geometry>
    </visual>
  </link>
</robot>
