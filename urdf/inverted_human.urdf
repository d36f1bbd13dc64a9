<?xml version="1.0"?>
<!-- inverted_human: planar arm, 6 revolute joints about z, total length 1.0000000000000002. Written by pdff::model::planar_arm_urdf. -->
<robot name="inverted_human">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.014084507042253523 0 0" rpy="0 0 0"/>
      <mass value="0.028169014084507046"/>
      <inertia ixx="0.0000014084507042253525" ixy="0" ixz="0" iyy="0.0000018626604565567053" iyz="0" izz="0.0000018626604565567053"/>
    </inertial>
    <visual>
      <origin xyz="0.014084507042253523 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.028169014084507046"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.014084507042253523 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.028169014084507046"/></geometry>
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
      <origin xyz="0.02112676056338028 0 0" rpy="0 0 0"/>
      <mass value="0.04225352112676056"/>
      <inertia ixx="0.0000021126760563380285" ixy="0" ixz="0" iyy="0.000006286479040878877" iyz="0" izz="0.000006286479040878877"/>
    </inertial>
    <visual>
      <origin xyz="0.02112676056338028 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.04225352112676056"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.02112676056338028 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.04225352112676056"/></geometry>
    </collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.028169014084507046 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.02112676056338028 0 0" rpy="0 0 0"/>
      <mass value="0.04225352112676056"/>
      <inertia ixx="0.0000021126760563380285" ixy="0" ixz="0" iyy="0.000006286479040878877" iyz="0" izz="0.000006286479040878877"/>
    </inertial>
    <visual>
      <origin xyz="0.02112676056338028 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.04225352112676056"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.02112676056338028 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.04225352112676056"/></geometry>
    </collision>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.04225352112676056 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0.05633802816901409 0 0" rpy="0 0 0"/>
      <mass value="0.11267605633802819"/>
      <inertia ixx="0.00000563380281690141" ixy="0" ixz="0" iyy="0.00011921026921962914" iyz="0" izz="0.00011921026921962914"/>
    </inertial>
    <visual>
      <origin xyz="0.05633802816901409 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.11267605633802819"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.05633802816901409 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.11267605633802819"/></geometry>
    </collision>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.04225352112676056 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.17605633802816903 0 0" rpy="0 0 0"/>
      <mass value="0.35211267605633806"/>
      <inertia ixx="0.000017605633802816906" ixy="0" ixz="0" iyy="0.0036380087042123146" iyz="0" izz="0.0036380087042123146"/>
    </inertial>
    <visual>
      <origin xyz="0.17605633802816903 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.35211267605633806"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.17605633802816903 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.35211267605633806"/></geometry>
    </collision>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.11267605633802819 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0.21126760563380284 0 0" rpy="0 0 0"/>
      <mass value="0.4225352112676057"/>
      <inertia ixx="0.000021126760563380285" ixy="0" ixz="0" iyy="0.006286479040878879" iyz="0" izz="0.006286479040878879"/>
    </inertial>
    <visual>
      <origin xyz="0.21126760563380284 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.4225352112676057"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.21126760563380284 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.4225352112676057"/></geometry>
    </collision>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.35211267605633806 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="tip"/>
  <joint name="tip_joint" type="fixed">
    <parent link="link6"/>
    <child link="tip"/>
    <origin xyz="0.4225352112676057 0 0" rpy="0 0 0"/>
  </joint>
</robot>
