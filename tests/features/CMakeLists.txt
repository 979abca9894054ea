monoscan_add_tests(features SOURCES column_features_test.cpp dct_texture_test.cpp feature_set_test.cpp hs_histogram_test.cpp hs_hist_features_test.cpp patch_features_test.cpp strip_sums_test.cpp
                   WITHOUT_AVX2_TOO)
