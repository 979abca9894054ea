# ROS 1 from Debian's plain -dev packages (no catkin workspace): roscpp and tf2_ros through
# pkg-config, rosbag by hand, message headers by path (docs/ros.md). Defines the interface target
# monoscan_ros_deps, or turns MONOSCAN_WITH_ROS off with a message when something is missing.
#
# Two Debian 12 quirks: ROS 1's message headers use std::allocator<void>::rebind, gone in C++20,
# so every translation unit that includes them is compiled as C++17 (src/ros1/CMakeLists.txt);
# and rosbag_storage.pc requires a ROS 1 `pluginlib.pc` that Debian does not ship (its
# pluginlib-dev is ROS 2's, with nested include folders and the class_loader, rcpputils, rcutils
# and ament_index_cpp it needs), so rosbag's include folders and libraries are listed here.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MONOSCAN_ROSCPP IMPORTED_TARGET roscpp tf2_ros)
set(monoscan_ros_missing)
if(NOT MONOSCAN_ROSCPP_FOUND)
  list(APPEND monoscan_ros_missing "roscpp.pc / tf2_ros.pc")
endif()
foreach(lib rosbag rosbag_storage roslz4 class_loader console_bridge ament_index_cpp rcpputils
            rcutils)
  find_library(MONOSCAN_ROS_LIB_${lib} ${lib})
  if(NOT MONOSCAN_ROS_LIB_${lib})
    list(APPEND monoscan_ros_missing "lib${lib}")
  endif()
endforeach()
set(monoscan_ros_includes)
foreach(header sensor_msgs/LaserScan.h nav_msgs/OccupancyGrid.h nav_msgs/Odometry.h
               rosbag/bag.h tf2_ros/buffer.h)
  string(MAKE_C_IDENTIFIER ${header} id)
  find_path(MONOSCAN_ROS_INC_${id} ${header})
  if(NOT MONOSCAN_ROS_INC_${id})
    list(APPEND monoscan_ros_missing ${header})
  endif()
endforeach()
foreach(pair "pluginlib/class_loader.hpp;pluginlib" "class_loader/class_loader.hpp;class_loader"
             "rcpputils/shared_library.hpp;rcpputils" "rcutils/types.h;rcutils"
             "ament_index_cpp/get_package_prefix.hpp;ament_index_cpp")
  list(GET pair 0 header)
  list(GET pair 1 suffix)
  string(MAKE_C_IDENTIFIER ${header} id)
  find_path(MONOSCAN_ROS_INC_${id} ${header} PATH_SUFFIXES ${suffix})
  if(MONOSCAN_ROS_INC_${id})
    list(APPEND monoscan_ros_includes ${MONOSCAN_ROS_INC_${id}})
  else()
    list(APPEND monoscan_ros_missing ${header})
  endif()
endforeach()
find_program(MONOSCAN_ROSCORE roscore)  # the node's test starts a real master
if(NOT MONOSCAN_ROSCORE)
  list(APPEND monoscan_ros_missing "roscore (ros-core)")
endif()

if(monoscan_ros_missing)
  string(REPLACE ";" ", " monoscan_ros_missing "${monoscan_ros_missing}")
  message(STATUS "MONOSCAN_WITH_ROS is ON but ${monoscan_ros_missing} not found "
                 "(scripts/install-deps): building without the ROS node and rosbag support")
  set(MONOSCAN_WITH_ROS OFF)
else()
  message(STATUS "ROS 1 found: building monoscan_node and rosbag support")
  add_library(monoscan_ros_deps INTERFACE)
  target_include_directories(monoscan_ros_deps SYSTEM INTERFACE ${monoscan_ros_includes})
  target_link_libraries(monoscan_ros_deps INTERFACE PkgConfig::MONOSCAN_ROSCPP
      ${MONOSCAN_ROS_LIB_rosbag} ${MONOSCAN_ROS_LIB_rosbag_storage} ${MONOSCAN_ROS_LIB_roslz4}
      ${MONOSCAN_ROS_LIB_class_loader} ${MONOSCAN_ROS_LIB_console_bridge}
      ${MONOSCAN_ROS_LIB_ament_index_cpp} ${MONOSCAN_ROS_LIB_rcpputils}
      ${MONOSCAN_ROS_LIB_rcutils})
endif()
