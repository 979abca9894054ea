<!-- monoscan_node: camera images in, sensor_msgs/LaserScan out (docs/ros.md).
     roslaunch monoscan monoscan.launch model:=model.yaml camera:=camera.yaml
     (the build folder's apps/monoscan_node on ROS_PACKAGE_PATH: docs/ros.md) -->
<launch>
  <arg name="model"/>                             <!-- model file from `monoscan train` -->
  <arg name="camera" default=""/>                 <!-- camera YAML: intrinsics + mount keys -->
  <arg name="dataset" default=""/>                <!-- or a dataset folder's camera and limits -->
  <arg name="columns" default="32"/>              <!-- beams per scan, 0 = every column -->
  <arg name="range_min" default="-1"/>            <!-- metres; < 0: the dataset's, else 0 -->
  <arg name="range_max" default="-1"/>            <!-- metres; < 0: the dataset's, else 5 -->
  <arg name="image" default="/camera/image_raw"/>
  <arg name="camera_info" default="/camera/camera_info"/>
  <arg name="scan" default="scan"/>
  <arg name="frame_id" default=""/>               <!-- "" = <image frame>_floor -->
  <arg name="base_frame" default="base_link"/>
  <arg name="use_tf" default="true"/>
  <arg name="tf_timeout" default="1.0"/>
  <arg name="publish_local_map" default="false"/>
  <arg name="local_map_resolution" default="0.05"/>

  <node pkg="monoscan" type="monoscan_node" name="monoscan" output="screen" required="true">
    <param name="model" value="$(arg model)"/>
    <param name="camera" value="$(arg camera)"/>
    <param name="dataset" value="$(arg dataset)"/>
    <param name="columns" value="$(arg columns)"/>
    <param name="range_min" value="$(arg range_min)"/>
    <param name="range_max" value="$(arg range_max)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="use_tf" value="$(arg use_tf)"/>
    <param name="tf_timeout" value="$(arg tf_timeout)"/>
    <param name="publish_local_map" value="$(arg publish_local_map)"/>
    <param name="local_map_resolution" value="$(arg local_map_resolution)"/>
    <remap from="image" to="$(arg image)"/>
    <remap from="camera_info" to="$(arg camera_info)"/>
    <remap from="scan" to="$(arg scan)"/>
  </node>
</launch>
