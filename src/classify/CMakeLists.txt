monoscan_add_module(classify
  SOURCES gaussian_process.cpp knn_classifier.cpp roc_auc.cpp
  PUBLIC_DEPS monoscan::features
  PRIVATE_DEPS ${LIBSVM_LIBRARY})
# nanoflann and libsvm are header locations outside the default search path on some systems.
get_target_property(_type monoscan_classify TYPE)
if(_type STREQUAL "INTERFACE_LIBRARY")
  target_include_directories(monoscan_classify INTERFACE ${NANOFLANN_INCLUDE_DIR} ${LIBSVM_INCLUDE_DIR})
else()
  target_include_directories(monoscan_classify PUBLIC ${NANOFLANN_INCLUDE_DIR} ${LIBSVM_INCLUDE_DIR})
endif()
