monoscan_add_module(features
  SOURCES binomial_rows.cpp column_features.cpp dct_texture.cpp feature_set.cpp hs_histogram.cpp patch_features.cpp patch_features_reference.cpp strip_sums.cpp
  PUBLIC_DEPS monoscan::core ${OpenCV_LIBS} Eigen3::Eigen)
# GCC vectorises at -O2 too, but with its "very cheap" cost model, which refuses any loop whose
# trip count is not known to be a multiple of the vector width: the running column sums of every
# column's patches (add_power) then run one value at a time. The -O3 cost model vectorises them:
# 17 % fewer instructions in an every-column scan at -O2, the same integers
# (docs/experiments/2026-12-24-pixellaser-speed-history.md). At -O3 this is its default. (Clang
# has no such option.)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(monoscan_features PRIVATE -fvect-cost-model=dynamic)
endif()
