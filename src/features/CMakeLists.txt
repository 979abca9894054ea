monoscan_add_module(features
  SOURCES feature_set.cpp patch_features.cpp strip_sums.cpp
  PUBLIC_DEPS monoscan::core ${OpenCV_LIBS} Eigen3::Eigen)
