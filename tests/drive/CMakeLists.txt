monoscan_add_tests(drive
  SOURCES config_test.cpp true_map_test.cpp camera_scans_test.cpp drive_loop_test.cpp
          travel_time_test.cpp
  LIBS monoscan::io)
