monoscan_add_tests(features SOURCES column_features_test.cpp feature_set_test.cpp patch_features_test.cpp strip_sums_test.cpp
                   WITHOUT_AVX2_TOO)
