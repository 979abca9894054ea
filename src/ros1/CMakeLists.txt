# ROS 1 messages, the node and bags (docs/ros.md); only with MONOSCAN_WITH_ROS (cmake/ros.cmake).
# C++17: Debian's ROS 1 message headers do not compile as C++20 (cmake/ros.cmake), so these
# files include only the C++17-clean parts of monoscan (core/, io/dataset.hpp,
# io/scan_service.hpp, ...).
monoscan_add_module(ros1
  SOURCES messages.cpp scan_node.cpp bag_io.cpp
  PUBLIC_DEPS monoscan::io monoscan_ros_deps ${OpenCV_LIBS})
set_target_properties(monoscan_ros1 PROPERTIES CXX_STANDARD 17)
