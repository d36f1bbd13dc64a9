<?xml version="1.0"?>
<!--
  mesh_arm_tool0: mesh_arm.urdf with a tool frame 'tool0' fixed on the
  wrist joint itself (offset 0), as some exporters write it, the hand's
  extent being only in its mesh. A marker on the last joint marks no tip:
  the tip is the far end of the hand's mesh, as for mesh_arm.urdf.
  Written for pdff's tests.
-->
<robot name="mesh_arm_tool0">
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
  <joint name="tool0_joint" type="fixed">
    <parent link="hand"/>
    <child link="tool0"/>
  </joint>
  <link name="tool0"/>
</robot>
