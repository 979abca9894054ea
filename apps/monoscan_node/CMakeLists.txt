# monoscan_node (docs/ros.md): C++17 as src/ros1, for ROS 1's message headers.
add_executable(monoscan_node main.cpp)
target_link_libraries(monoscan_node PRIVATE monoscan::ros1)
set_target_properties(monoscan_node PROPERTIES CXX_STANDARD 17)
monoscan_set_warnings(monoscan_node)
# roslaunch finds the node through a package: package.xml and the launch file go beside the
# binary, whose folder is then put on ROS_PACKAGE_PATH (docs/ros.md).
configure_file(package.xml ${CMAKE_CURRENT_BINARY_DIR}/package.xml COPYONLY)
configure_file(monoscan.launch ${CMAKE_CURRENT_BINARY_DIR}/monoscan.launch COPYONLY)
