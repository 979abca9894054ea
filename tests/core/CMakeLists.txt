monoscan_add_tests(core SOURCES pose2_test.cpp range_scan_test.cpp camera_model_test.cpp error_test.cpp)
