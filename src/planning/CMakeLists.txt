monoscan_add_module(planning
  SOURCES config.cpp costmap.cpp astar.cpp avoidance.cpp
  PUBLIC_DEPS monoscan::mapping)
