monoscan_add_tests(planning
  SOURCES config_test.cpp costmap_test.cpp astar_test.cpp avoidance_test.cpp)
