monoscan_add_module(localization
  SOURCES config.cpp motion_model.cpp likelihood_field.cpp mcl.cpp odometry_noise.cpp
          trajectory_error.cpp tracking_score.cpp
  PUBLIC_DEPS monoscan::mapping)
