monoscan_add_module(slam
  SOURCES manhattan_heading.cpp trajectory_error.cpp
  PUBLIC_DEPS monoscan::segment monoscan::core)
