monoscan_add_tests(slam
  SOURCES distance_map_test.cpp scan_matcher_test.cpp rbpf_test.cpp coreslam_test.cpp
          odometry_source_test.cpp trajectory_error_test.cpp
          manhattan_heading_test.cpp wall_run_metrics_test.cpp
          rbpf_walls_test.cpp)
