monoscan_add_module(features
  SOURCES
  PUBLIC_DEPS monoscan::core ${OpenCV_LIBS} Eigen3::Eigen)
