<?xml version="1.0"?>
<!--
  panda_like: a 7-DOF arm with the published kinematics of a Franka Emika Panda
  (joint origins and limits), a flange link and a hand with two prismatic
  fingers, written for pdff's tests. Masses are rounded, inertias simple; the
  visuals name mesh files that do not exist (pdff never reads meshes).
  Not a copy of any file.

  Joints 2, 4 and 6 have parallel axes at the zero posture of joints 1, 3, 5
  and 7: the README ("Bringing your own robot") carves that planar arm out
  with the joints option panda_joint2,panda_joint4,panda_joint6; the hand is
  the tip and the fingers are ignored.
-->
<robot name="panda_like">
  <link name="panda_link0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.92"/>
      <inertia ixx="0.01168" ixy="0" ixz="0" iyy="0.01168" iyz="0" izz="0.01168"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_like/meshes/visual/link0.dae"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.74"/>
      <inertia ixx="0.01096" ixy="0" ixz="0" iyy="0.01096" iyz="0" izz="0.01096"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_like/meshes/visual/link1.dae"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.74"/>
      <inertia ixx="0.01096" ixy="0" ixz="0" iyy="0.01096" iyz="0" izz="0.01096"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_like/meshes/visual/link2.dae"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.38"/>
      <inertia ixx="0.00952" ixy="0" ixz="0" iyy="0.00952" iyz="0" izz="0.00952"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_like/meshes/visual/link3.dae"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.38"/>
      <inertia ixx="0.00952" ixy="0" ixz="0" iyy="0.00952" iyz="0" izz="0.00952"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_like/meshes/visual/link4.dae"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.74"/>
      <inertia ixx="0.01096" ixy="0" ixz="0" iyy="0.01096" iyz="0" izz="0.01096"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_like/meshes/visual/link5.dae"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.55"/>
      <inertia ixx="0.0062" ixy="0" ixz="0" iyy="0.0062" iyz="0" izz="0.0062"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_like/meshes/visual/link6.dae"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.00216" ixy="0" ixz="0" iyy="0.00216" iyz="0" izz="0.00216"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_like/meshes/visual/link7.dae"/></geometry>
    </visual>
  </link>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="panda_hand">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.00292" ixy="0" ixz="0" iyy="0.00292" iyz="0" izz="0.00292"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_like/meshes/visual/hand.dae"/></geometry>
    </visual>
  </link>
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <link name="panda_leftfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="6e-05" ixy="0" ixz="0" iyy="6e-05" iyz="0" izz="6e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_like/meshes/visual/finger.dae"/></geometry>
    </visual>
  </link>
  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" effort="20" velocity="0.2"/>
    <mimic joint="panda_finger_joint1"/>
  </joint>
  <link name="panda_rightfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="6e-05" ixy="0" ixz="0" iyy="6e-05" iyz="0" izz="6e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://franka_like/meshes/visual/finger.dae"/></geometry>
    </visual>
  </link>
</robot>
