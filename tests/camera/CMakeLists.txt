monoscan_add_tests(camera SOURCES
  brightness_test.cpp
  calibration_test.cpp
  floor_from_depth_test.cpp
  floor_frame_test.cpp
  floor_projection_test.cpp
  ipm_test.cpp
  mount_test.cpp
  noise_test.cpp
  omni_test.cpp
  range_model_test.cpp
  undistort_test.cpp)
