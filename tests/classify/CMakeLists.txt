monoscan_add_tests(classify SOURCES colour_classifier_test.cpp fusion_test.cpp gaussian_process_test.cpp
                   knn_classifier_test.cpp
                   patch_grid_test.cpp pixel_confusion_test.cpp relaxation_test.cpp roc_auc_test.cpp
                   texture_classifier_test.cpp)
