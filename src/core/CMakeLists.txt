monoscan_add_module(core
  SOURCES error.cpp pose2.cpp range_scan.cpp camera_model.cpp cpu_clones.cpp
  PUBLIC_DEPS Eigen3::Eigen)
