// monoscan_node: the ROS 1 node that turns camera images into LaserScans (docs/ros.md).
//   rosrun-free: monoscan_node _model:=model.yaml _camera:=camera.yaml image:=/camera/image_raw

#include <exception>
#include <iostream>

#include <ros/ros.h>

#include "ros1/scan_node.hpp"

int main(int argc, char** argv) {
    ros::init(argc, argv, "monoscan_node");
    try {
        monoscan::ros1::ScanNode node(ros::NodeHandle(), ros::NodeHandle("~"));
        ros::spin();
        // After ros::spin the node is shut down and rosconsole may drop messages: plain stdout.
        std::cout << node.summary() << std::endl;
    } catch (const std::exception& e) {
        ROS_FATAL_STREAM("monoscan_node: " << e.what());
        return 1;
    }
    return 0;
}
