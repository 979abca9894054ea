monoscan_add_tests(classify SOURCES knn_classifier_test.cpp roc_auc_test.cpp)
