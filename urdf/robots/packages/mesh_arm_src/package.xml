<?xml version="1.0"?>
<!-- A ROS robot description package written for pdff's tests: its folder
     (mesh_arm_src) is not named after the package (mesh_arm_description),
     as often in a workspace; its URDF names its meshes package://. -->
<package format="3">
  <name>mesh_arm_description</name>
  <version>0.1.0</version>
  <description>A three-link planar arm whose geometry is all meshes (pdff test data).</description>
  <maintainer email="pdff@example.org">pdff</maintainer>
  <license>MIT OR Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
