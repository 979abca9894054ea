monoscan_add_module(classify
  SOURCES colour_classifier.cpp fusion.cpp gaussian_process.cpp knn_classifier.cpp patch_grid.cpp pixel_confusion.cpp relaxation.cpp roc_auc.cpp texture_classifier.cpp
  PUBLIC_DEPS monoscan::features
  PRIVATE_DEPS ${LIBSVM_LIBRARY})
# nanoflann and libsvm are header locations outside the default search path on some systems.
get_target_property(_type monoscan_classify TYPE)
if(_type STREQUAL "INTERFACE_LIBRARY")
  target_include_directories(monoscan_classify INTERFACE ${NANOFLANN_INCLUDE_DIR} ${LIBSVM_INCLUDE_DIR})
else()
  target_include_directories(monoscan_classify PUBLIC ${NANOFLANN_INCLUDE_DIR} ${LIBSVM_INCLUDE_DIR})
endif()
# The texture SVM's kernel loop and the relaxation sweep run over support vectors and patches,
# whose counts are not known to be multiples of the vector width: GCC's -O2 "very cheap" cost
# model leaves such loops scalar, the dynamic one vectorises them (as for features).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(monoscan_classify PRIVATE -fvect-cost-model=dynamic)
endif()
