# The ROS 1 adapters (docs/ros.md), only with MONOSCAN_WITH_ROS: message conversions, bags
# through `monoscan import rosbag` / `scan --rosbag-out`, and monoscan_node against a real
# roscore (node_test.cpp, ros_master.hpp). C++17 like src/ros1 (cmake/ros.cmake).
if(MONOSCAN_WITH_ROS)
  monoscan_add_tests(ros1 SOURCES messages_test.cpp bag_io_test.cpp node_test.cpp ros_master.cpp)
  set_target_properties(test_ros1 PROPERTIES CXX_STANDARD 17)
  target_compile_definitions(test_ros1 PRIVATE MONOSCAN_BIN="$<TARGET_FILE:monoscan>"
                             MONOSCAN_NODE_BIN="$<TARGET_FILE:monoscan_node>")
  add_dependencies(test_ros1 monoscan monoscan_node)
endif()
