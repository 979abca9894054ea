monoscan_add_tests(localization
  SOURCES config_test.cpp motion_model_test.cpp likelihood_field_test.cpp mcl_test.cpp
          odometry_noise_test.cpp tracking_score_test.cpp)
