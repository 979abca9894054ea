<?xml version="1.0"?>
<!-- Lets roslaunch find monoscan_node: CMake copies this file and monoscan.launch beside the
     built node, and that folder goes on ROS_PACKAGE_PATH (docs/ros.md). Not a catkin package. -->
<package format="2">
  <name>monoscan</name>
  <version>0.1.0</version>
  <description>Laser-like range scans from one ordinary camera: the ROS 1 node</description>
  <maintainer email="monoscan@example.org">monoscan</maintainer>
  <license>see the repository</license>
</package>
