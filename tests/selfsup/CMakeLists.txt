monoscan_add_tests(selfsup SOURCES ground_labels_test.cpp image_labels_test.cpp retrain_trigger_test.cpp
                   LIBS monoscan::sim)
